// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>
#include <pcl_terrain/simulation/world.h>
#include <pcl_terrain/visualization/grid_image.h>
#include <pcl_terrain/visualization/scene.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace pcl_terrain {

Viewpoint
viewpointFromName(const std::string& name)
{
  if (name == "follow")
    return Viewpoint::follow;
  if (name == "top")
    return Viewpoint::top_down;
  if (name == "sensor")
    return Viewpoint::sensor;
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::viewpointFromName] viewpoint = '" << name
                                          << "'; expected follow, top or sensor");
}

namespace scene {

namespace {

Rgb
rgbOf(const cv::Scalar& bgr)
{
  return {static_cast<std::uint8_t>(bgr[2]), static_cast<std::uint8_t>(bgr[1]), static_cast<std::uint8_t>(bgr[0])};
}

GridImageOptions
rampOptions(float height_min, float height_max)
{
  GridImageOptions options;
  options.height_min = height_min;
  options.height_max = height_max;
  return options;
}

bool
finite(const pcl::PointXYZI& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

} // namespace

ScenePoints
cloudByClass(const pcl::PointCloud<pcl::PointXYZI>& cloud,
             const Eigen::Isometry3f& world_T_sensor,
             const std::vector<int>& labels,
             const std::vector<std::string>& class_names)
{
  constexpr const char* where = "pcl_terrain::scene::cloudByClass";
  if (labels.size() != cloud.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << labels.size() << " labels for a cloud of "
                                            << cloud.size() << " points; expected one per point");
  ScenePoints points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int c = labels[i];
    if (c != no_class && (c < 0 || c >= static_cast<int>(class_names.size())))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] point " << i << " has class " << c << "; expected 0 … "
                                              << static_cast<int>(class_names.size()) - 1 << " or no_class");
    if (!finite(cloud[i]))
      continue;
    points.positions.push_back(world_T_sensor * cloud[i].getVector3fMap());
    points.colours.push_back(c == no_class ? unclassified_colour
                                           : classColour(class_names[static_cast<std::size_t>(c)], c));
  }
  return points;
}

ScenePoints
cloudByHeight(const pcl::PointCloud<pcl::PointXYZI>& cloud,
              const Eigen::Isometry3f& world_T_sensor,
              float height_min,
              float height_max)
{
  const GridImageOptions ramp = rampOptions(height_min, height_max);
  ScenePoints points;
  for (const auto& p : cloud) {
    if (!finite(p))
      continue;
    points.positions.push_back(world_T_sensor * p.getVector3fMap());
    points.colours.push_back(rgbOf(grid_image::heightColour(points.positions.back().z(), ramp)));
  }
  return points;
}

ScenePoints
cloudByStatus(const pcl::PointCloud<pcl::PointXYZI>& raw,
              const pcl::PointCloud<pcl::PointXYZI>& valid,
              const pcl::Indices& kept,
              const Eigen::Isometry3f& world_T_sensor)
{
  constexpr const char* where = "pcl_terrain::scene::cloudByStatus";
  if (valid.size() != raw.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the valid cloud has " << valid.size()
                                            << " points, the raw one " << raw.size() << "; expected the same");
  std::vector<bool> is_kept(raw.size(), false);
  for (const auto index : kept) {
    if (index < 0 || static_cast<std::size_t>(index) >= raw.size())
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] kept index " << index << " outside the cloud of "
                                              << raw.size() << " points");
    is_kept[static_cast<std::size_t>(index)] = true;
  }
  ScenePoints points;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!finite(raw[i]))
      continue;
    points.positions.push_back(world_T_sensor * raw[i].getVector3fMap());
    points.colours.push_back(is_kept[i] ? kept_point_colour : finite(valid[i]) ? outlier_point_colour
                                                                               : invalid_point_colour);
  }
  return points;
}

std::vector<LegendEntry>
classLegend(const std::vector<std::string>& class_names)
{
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < class_names.size(); ++i)
    legend.push_back({class_names[i], classColour(class_names[i], static_cast<int>(i))});
  return legend;
}

std::vector<LegendEntry>
statusLegend()
{
  return {{"kept", kept_point_colour}, {"radius outlier", outlier_point_colour}, {"invalid return", invalid_point_colour}};
}

std::vector<LegendEntry>
heightLegend(float height_min, float height_max)
{
  std::vector<LegendEntry> legend;
  for (const auto& [text, colour] : grid_image::heightLegend(rampOptions(height_min, height_max)))
    legend.push_back({text, rgbOf(colour)});
  return legend;
}

std::vector<LegendEntry>
localizationLegend(const SceneLocalization& localization)
{
  std::vector<LegendEntry> legend;
  if (!localization.particles.empty())
    legend.push_back({"particles", particle_colour});
  if (localization.estimate)
    legend.push_back({"estimated pose", estimated_pose_colour});
  if (localization.truth)
    legend.push_back({"true pose", true_pose_colour});
  return legend;
}

SceneMap
mapFromRaster(const io::TerrainRaster& raster, const simulation::World* world)
{
  SceneMap map;
  map.resolution_m = raster.resolution_m;
  map.origin_m = raster.origin_m;
  const int rows = raster.classes.rows, cols = raster.classes.cols;
  map.classes.resize(rows, cols);
  if (world != nullptr)
    map.elevation_m.resize(rows, cols);
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col) {
      const std::uint8_t label = raster.classes.at<std::uint8_t>(row, col);
      map.classes(row, col) = label == io::drive_no_label ? no_class : label;
      if (world != nullptr) {
        const double x = map.origin_m.x() + (col + 0.5) * map.resolution_m;
        const double y = map.origin_m.y() + (rows - row - 0.5) * map.resolution_m;
        map.elevation_m(row, col) = world->groundHeight(static_cast<float>(x), static_cast<float>(y));
      }
    }
  return map;
}

std::vector<std::string>
mapClassNames(const TerrainMap& map)
{
  std::vector<std::string> names = map.parameters().class_names;
  names.push_back(obstacle_class_name);
  return names;
}

SceneMap
mapFromTerrainMap(const TerrainMap& map, float obstacle_height_m)
{
  if (!std::isfinite(obstacle_height_m))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::scene::mapFromTerrainMap] obstacle_height_m = "
                                            << obstacle_height_m << "; expected a finite height");
  SceneMap scene_map;
  scene_map.resolution_m = map.resolution();
  scene_map.origin_m = map.origin();
  const int rows = map.size().y(), cols = map.size().x();
  scene_map.classes.resize(rows, cols);
  scene_map.elevation_m.resize(rows, cols);
  const int obstacle = map.classCount();
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int cell = it.linearIndex();
    const float h = map.heights()(cell);
    const int row = rows - 1 - it->y(), col = it->x();
    scene_map.classes(row, col) = std::isfinite(h) && h > obstacle_height_m ? obstacle : map.mostProbableClass(cell);
    scene_map.elevation_m(row, col) = h;
  }
  return scene_map;
}

std::vector<SceneBox>
boxesFromWorld(const simulation::World& world)
{
  std::vector<SceneBox> boxes;
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const simulation::Obstacle& obstacle = world.obstacles[i];
    SceneBox box;
    const bool cylinder = obstacle.shape == simulation::Shape::cylinder;
    const float length = cylinder ? 2.0f * obstacle.size.x() : obstacle.size.x();
    const float width = cylinder ? 2.0f * obstacle.size.x() : obstacle.size.y();
    box.size = {length, width, obstacle.z_max_m - obstacle.z_min_m};
    box.centre = {obstacle.centre.x(), obstacle.centre.y(), 0.5f * (obstacle.z_min_m + obstacle.z_max_m)};
    box.yaw_rad = cylinder ? 0.0f : obstacle.yaw_rad;
    box.label = obstacle.object_class;
    const int object_class = world.objectClassOf(static_cast<int>(i));
    box.colour = classColour(obstacle.object_class, object_class);
    boxes.push_back(box);
  }
  return boxes;
}

std::vector<SceneBox>
boxesFromObjects(const ClassifiedObjects& objects,
                 const Eigen::Isometry3d& world_T_ground,
                 const std::vector<std::string>& object_class_names)
{
  std::vector<SceneBox> boxes;
  const std::vector<UprightBox>& found = objects.detected.features.boxes;
  for (std::size_t o = 0; o < found.size() && o < objects.classes.size(); ++o) {
    const int object_class = objects.classes[o];
    if (object_class < 0 || static_cast<std::size_t>(object_class) >= object_class_names.size())
      PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::scene::boxesFromObjects] object " << o << ": class " << object_class
                                              << "; expected an index below " << object_class_names.size()
                                              << " (the object model's classes)");
    const UprightBox& box = found[o];
    const Eigen::Vector3d axis = world_T_ground.linear() * Eigen::Vector3d(std::cos(box.yaw_rad), std::sin(box.yaw_rad), 0.0);
    SceneBox scene_box;
    scene_box.centre = (world_T_ground * Eigen::Vector3d(box.centre.x(), box.centre.y(), 0.5 * box.height_m)).cast<float>();
    scene_box.size = {box.length_m, box.width_m, box.height_m};
    scene_box.yaw_rad = static_cast<float>(std::atan2(axis.y(), axis.x()));
    scene_box.label = object_class_names[static_cast<std::size_t>(object_class)];
    scene_box.colour = classColour(scene_box.label, object_class);
    boxes.push_back(scene_box);
  }
  return boxes;
}

Scene
wholeMap(const TerrainMap& map, float obstacle_height_m, const std::string& name)
{
  Scene scene;
  scene.class_names = mapClassNames(map);
  scene.map = std::make_shared<const SceneMap>(mapFromTerrainMap(map, obstacle_height_m));
  scene.legend = classLegend(scene.class_names);
  const Eigen::Vector2d centre = map.origin() + 0.5 * map.length().matrix();
  scene.world_T_robot =
      Eigen::Translation3d(centre.x(), centre.y(), 0.0) * Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ());
  // No sensor: a point above the robot, so that the sensor view looks over the map.
  scene.world_T_sensor = scene.world_T_robot * Eigen::Translation3d(0.0, 0.0, 1.0);
  std::ostringstream title;
  title << std::fixed << std::setprecision(1) << name << "  map " << map.size().x() << " x " << map.size().y()
        << " cells of " << map.resolution() << " m  (" << map.length().x() << " x " << map.length().y() << " m)";
  scene.title = title.str();
  return scene;
}

Scene
classifiedFrame(const SpatioTemporalFrame& frame,
                const pcl::PointCloud<pcl::PointXYZI>& cloud,
                const Eigen::Isometry3d& map_T_sensor,
                const TerrainMap& map,
                const cv::Mat& image,
                float obstacle_height_m)
{
  const TerrainClassification& classification = frame.classification;
  const std::vector<int>& cell_classes =
      classification.spatial.empty() ? classification.cellwise : classification.spatial;
  Scene scene;
  scene.class_names = mapClassNames(map);
  scene.map = std::make_shared<const SceneMap>(mapFromTerrainMap(map, obstacle_height_m));
  const Eigen::Isometry3f world_T_sensor = map_T_sensor.cast<float>();
  scene.cloud = cloudByClass(cloud, world_T_sensor, pointLabelsFromCells(frame.lidar.grid, cell_classes), scene.class_names);
  scene.grid = SceneGrid{frame.lidar.grid, world_T_sensor * frame.lidar.grid.groundFromSensor().inverse(), cell_classes};
  scene.world_T_robot = frame.map_T_ground;
  scene.world_T_sensor = map_T_sensor;
  scene.legend = classLegend(scene.class_names);
  if (!image.empty() && !classification.patches.empty())
    scene.camera_panel = grid_image::cameraOverlay(image, classification.patches, cell_classes, scene.class_names,
                                                   "camera, classified cells");
  return scene;
}

} // namespace scene
} // namespace pcl_terrain
