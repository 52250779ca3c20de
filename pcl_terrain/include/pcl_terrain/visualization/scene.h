// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

class TerrainMap;
struct SpatioTemporalFrame;
struct ClassifiedObjects;
namespace io {
struct TerrainRaster;
}
namespace simulation {
struct World;
}

/** \brief Where SceneRenderer's virtual camera looks from.
 * \ingroup visualization
 */
enum class Viewpoint {
  follow,   ///< behind and above the robot, looking ahead along its heading (perspective)
  top_down, ///< straight down, the robot's heading pointing up in the image (orthographic)
  sensor    ///< from the LiDAR, along its x axis (perspective)
};

/** \brief The viewpoint called `follow`, `top` or `sensor`.
 * \throws InvalidParameter for any other name */
Viewpoint
viewpointFromName(const std::string& name);

/** \brief One coloured square and its text in a scene's legend. */
struct LegendEntry {
  std::string text;
  Rgb colour;
};

/** \brief Points with one colour each, world frame, metres. */
struct ScenePoints {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Rgb> colours; ///< one per position
};

/** \brief A terrain grid placed in the world: every non-empty cell a quad on the ground plane
 * in its class colour, obstacle cells raised to their height in the obstacle colour. */
struct SceneGrid {
  TerrainGrid grid;
  Eigen::Isometry3f world_T_ground{Eigen::Isometry3f::Identity()}; ///< the grid's ground frame in the world
  /** \brief Class index per cell into Scene::class_names (no_class: the unclassified grey);
   * empty: every non-obstacle cell unclassified. */
  std::vector<int> cell_classes;
};

/** \brief A terrain map as plain values: a class raster and an elevation raster over the world's
 * x-y plane, drawn as a surface at the elevation textured with the class colours.
 * \details Cell (row, col) covers x ∈ [x0 + col·r, x0 + (col+1)·r) and
 * y ∈ [y1 − (row+1)·r, y1 − row·r) with (x0, y0) = origin_m, y1 = y0 + rows·r: row 0 is the
 * northmost row, as in io::TerrainRaster and the map PNGs.
 */
struct SceneMap {
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> classes; ///< index into Scene::class_names, or no_class
  /** \brief Ground height per cell, metres, NaN = no data (drawn at z = 0); empty = flat. */
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> elevation_m;
  double resolution_m{0.2};           ///< cell side r, metres
  Eigen::Vector2d origin_m{0.0, 0.0}; ///< world (x, y) of the lower-left (south-west) corner
};

/** \brief An upright oriented box with its class, world frame. */
struct SceneBox {
  Eigen::Vector3f centre{0.0f, 0.0f, 0.0f}; ///< box centre, metres
  Eigen::Vector3f size{1.0f, 1.0f, 1.0f};   ///< length (along yaw), width, height, metres
  float yaw_rad{0.0f};                      ///< heading of the length axis, radians
  std::string label;                        ///< drawn above the box, e.g. its object class
  Rgb colour{{220, 30, 30}};                ///< edges and label
};

/** \brief Monte Carlo localization as seen: particles and the estimated and true robot pose,
 * each pose (x, y, yaw) in metres and radians on the world's ground plane. */
struct SceneLocalization {
  std::vector<Eigen::Vector3d> particles;
  std::optional<Eigen::Vector3d> estimate;
  std::optional<Eigen::Vector3d> truth;
};

/** \brief Colours of the localization layer. */
inline constexpr Rgb particle_colour{{255, 255, 255}};
inline constexpr Rgb estimated_pose_colour{{0, 230, 230}};
inline constexpr Rgb true_pose_colour{{255, 0, 255}};
/** \brief Colour of grid cells and map cells without a class. */
inline constexpr Rgb unclassified_colour{{150, 150, 150}};

/** \brief Everything SceneRenderer draws in one view; every part is optional.
 * \details Positions are in one world frame (x east or forward, z up, metres). For a single
 * cloud without poses the grid's ground frame serves as the world.
 * \ingroup visualization
 */
struct Scene {
  std::vector<std::string> class_names; ///< terrain classes of the grid's and the map's indices
  ScenePoints cloud;                    ///< empty: no cloud
  std::optional<SceneGrid> grid;
  /** \brief Shared, because a drive's map is the same for every frame: the renderer keeps the
   * surface built for the last map it was given and rebuilds it only for another one. */
  std::shared_ptr<const SceneMap> map;
  std::vector<SceneBox> boxes;
  SceneLocalization localization;
  /** \brief The robot frame (on the ground, x forward, z up) that `follow` and `top_down` frame. */
  Eigen::Isometry3d world_T_robot{Eigen::Isometry3d::Identity()};
  /** \brief The LiDAR frame that the `sensor` view looks from. */
  Eigen::Isometry3d world_T_sensor{Eigen::Isometry3d::Identity()};
  std::string title;               ///< the title line, e.g. frame, time, rates
  std::vector<LegendEntry> legend; ///< drawn top left under the title, in order
  /** \brief A BGR image placed right of the view, e.g. grid_image::cameraOverlay(); empty: none. */
  cv::Mat camera_panel;
};

/** \brief Builders of scene layers from the library's values.
 * \ingroup visualization
 */
namespace scene {

/** \brief The finite points of a cloud, coloured by class (classColour()), no_class grey.
 * \param[in] cloud sensor frame
 * \param[in] world_T_sensor where the sensor is in the scene's world
 * \param[in] labels class index per point into class_names, or no_class
 * \throws InvalidParameter if labels are not one per point or an index is out of range
 */
ScenePoints
cloudByClass(const pcl::PointCloud<pcl::PointXYZI>& cloud,
             const Eigen::Isometry3f& world_T_sensor,
             const std::vector<int>& labels,
             const std::vector<std::string>& class_names);

/** \brief The finite points of a cloud coloured by world height on the ramp of
 * grid_image::height() from height_min (blue) to height_max (red), metres. */
ScenePoints
cloudByHeight(const pcl::PointCloud<pcl::PointXYZI>& cloud,
              const Eigen::Isometry3f& world_T_sensor,
              float height_min,
              float height_max);

/** \brief Colours of cloudByStatus(). */
inline constexpr Rgb kept_point_colour{{235, 235, 235}};
inline constexpr Rgb outlier_point_colour{{255, 140, 0}};
inline constexpr Rgb invalid_point_colour{{170, 80, 255}};

/** \brief The points of a raw frame coloured by what the filters of §4.3.1 did with them: kept,
 * removed as radius outlier, or an invalid return (drawn where the sensor reported it, if finite).
 * \param[in] raw the frame as read
 * \param[in] valid raw with invalid returns set to NaN (LidarGridFrame::valid), same size
 * \param[in] kept indices of the points that survived both filters
 * \throws InvalidParameter if valid's size differs from raw's or an index is out of range
 */
ScenePoints
cloudByStatus(const pcl::PointCloud<pcl::PointXYZI>& raw,
              const pcl::PointCloud<pcl::PointXYZI>& valid,
              const pcl::Indices& kept,
              const Eigen::Isometry3f& world_T_sensor);

/** \brief Legend of the classes (classColour()), in index order. */
std::vector<LegendEntry>
classLegend(const std::vector<std::string>& class_names);

/** \brief Legend of cloudByStatus(). */
std::vector<LegendEntry>
statusLegend();

/** \brief Legend of cloudByHeight(): the two ends and the middle of the ramp. */
std::vector<LegendEntry>
heightLegend(float height_min, float height_max);

/** \brief Legend of the localization layer: those of particles, estimate, truth that `localization` has. */
std::vector<LegendEntry>
localizationLegend(const SceneLocalization& localization);

/** \brief A drive's true terrain map (io::TerrainRaster) as a scene map, with the elevation of
 * the drive's world (simulation::World::groundHeight() at each cell centre) when `world` is given.
 * \details The raster's classes must be those of the scene (they are the drive's classes). */
SceneMap
mapFromRaster(const io::TerrainRaster& raster, const simulation::World* world = nullptr);

/** \brief The class names of a scene that shows mapFromTerrainMap(map): the map's terrain
 * classes followed by pcl_terrain::obstacle_class_name, whose index K marks the obstacle cells. */
std::vector<std::string>
mapClassNames(const TerrainMap& map);

/** \brief A TerrainMap of the mapping module (§6.3–6.4) as a scene map: each cell textured with
 * its most probable class (TerrainMap::mostProbableClass(), no_class without data), the height h
 * as the elevation surface, and the obstacle cells (h > obstacle_height_m, the rule of the
 * ElevationFilter and of the map's obstacle layer) raised to their height in the obstacle colour.
 * \details Row 0 of the result is the map's northmost row (iy = size_y − 1), column = ix; the
 * origin is the map's. Obstacle cells get class index K = map.classCount(): draw the result with
 * Scene::class_names = mapClassNames(map).
 * \param[in] map the map, e.g. io::loadTerrainMap() or SpatioTemporalPipeline::map()
 * \param[in] obstacle_height_m τ, metres (ElevationFilterParameters::obstacle_height, 0.15 m)
 * \throws InvalidParameter for a non-finite τ
 * \code
 * const pcl_terrain::TerrainMap map = pcl_terrain::io::loadTerrainMap("out/map");
 * pcl_terrain::Scene scene;
 * scene.class_names = pcl_terrain::scene::mapClassNames(map);
 * scene.map = std::make_shared<const pcl_terrain::SceneMap>(pcl_terrain::scene::mapFromTerrainMap(map, 0.15f));
 * \endcode
 * \ingroup visualization */
SceneMap
mapFromTerrainMap(const TerrainMap& map, float obstacle_height_m);

/** \brief A saved map on its own, as `pcl_terrain view MAP_DIR` shows it: mapFromTerrainMap(),
 * the class legend, the robot at the map's centre facing north (so that the top view is north-up
 * like the map's PNGs) and a title naming the map and its size. Render it with the framing of
 * wholeMapFraming(), which fits the whole map into the view.
 * \param[in] obstacle_height_m τ of the map's obstacle cells (the one it was built with)
 * \param[in] name shown in the title, e.g. the map directory's name
 * \throws InvalidParameter as mapFromTerrainMap()
 * \code
 * const pcl_terrain::TerrainMap map = pcl_terrain::io::loadTerrainMap("out/map");
 * pcl_terrain::SceneRenderer renderer(pcl_terrain::wholeMapFraming(map, {}));
 * cv::Mat top = renderer.render(pcl_terrain::scene::wholeMap(map, 0.15f, "map"), pcl_terrain::Viewpoint::top_down);
 * \endcode
 * \ingroup visualization */
Scene
wholeMap(const TerrainMap& map, float obstacle_height_m, const std::string& name);

/** \brief The obstacles of a simulated world as boxes labelled with their object class; a
 * cylinder becomes its bounding box. Colours: classColour() of the object class and its index. */
std::vector<SceneBox>
boxesFromWorld(const simulation::World& world);

/** \brief A frame's classified objects (§6.6) as boxes labelled with their most probable object
 * class, in classColour() of that class and its index.
 * \param[in] objects e.g. SpatioTemporalFrame::objects; boxes in the frame's ground frame
 * \param[in] world_T_ground the frame's ground frame in the scene's world (SpatioTemporalFrame::map_T_ground)
 * \param[in] object_class_names the object model's classes (TerrainMapParameters::object_class_names)
 * \throws InvalidParameter for a class index outside object_class_names
 * \ingroup visualization */
std::vector<SceneBox>
boxesFromObjects(const ClassifiedObjects& objects,
                 const Eigen::Isometry3d& world_T_ground,
                 const std::vector<std::string>& object_class_names);

/** \brief The scene of one frame of SpatioTemporalPipeline, as `pcl_terrain live` shows it: the
 * map so far (mapFromTerrainMap()), the cloud and the grid coloured by the predicted class (the
 * CRF's where there is one, else cell-wise), the robot at the frame's ground frame, the class
 * legend and, when the frame had an image, the camera panel with the classified cells.
 * \param[in] frame the pipeline's result for `cloud`
 * \param[in] cloud the frame's sensor-frame cloud
 * \param[in] map_T_sensor the pose the frame was processed at
 * \param[in] map the map after the frame (or a copy of it)
 * \param[in] image the frame's BGR image, or empty
 * \param[in] obstacle_height_m τ of the map's obstacle cells
 * \throws InvalidParameter as mapFromTerrainMap()
 * \ingroup visualization */
Scene
classifiedFrame(const SpatioTemporalFrame& frame,
                const pcl::PointCloud<pcl::PointXYZI>& cloud,
                const Eigen::Isometry3d& map_T_sensor,
                const TerrainMap& map,
                const cv::Mat& image,
                float obstacle_height_m);

} // namespace scene
} // namespace pcl_terrain
