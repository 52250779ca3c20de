// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/simulation/camera_response.h>
#include <pcl_terrain/simulation/ground_photos.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief The shape of a terrain class's surface micro-relief.
 * \ingroup simulation
 */
enum class Relief : std::uint8_t {
  smooth,       ///< asphalt: white height noise of `amplitude_m` on a 1 cm lattice
  tiles,        ///< square tiles of `scale_m` with joints `amplitude_m` deep and 1 cm wide
  cobblestones, ///< domed stones of `scale_m` in a running bond, joints `amplitude_m` deep
  gravel,       ///< value noise of `amplitude_m` at the stone size `scale_m`
  grass         ///< a blade layer `amplitude_m` high that stops a beam with `density` per metre of height
};

/** \brief The material of one terrain class: near-infrared reflectance, micro-relief, camera look.
 * \details The LiDAR intensity of a return is (§4.2: material, range and angle of incidence)
 * \code
 *   I = ρ · cos(θ)^incidence_exponent · (1 + range_gain · (r − 2 m))       ρ ~ N(ρ_patch, reflectance_sigma)
 * \endcode
 * where θ is the angle between the beam and the surface normal, r the range, and ρ_patch =
 * reflectance_mean + N(0, patch_sigma) is drawn once per region (patches of one class differ).
 * The spreads overlap on purpose: the classes are not separable by intensity alone.
 * \ingroup simulation
 */
struct Material {
  std::string name;                ///< the terrain class
  float reflectance_mean{0.3f};    ///< NIR reflectance at normal incidence, (0, 1)
  float reflectance_sigma{0.05f};  ///< spread between points of one patch
  float patch_sigma{0.02f};        ///< spread of the patch mean between regions
  float incidence_exponent{1.0f};  ///< 1 = Lambertian; < 1 for rough or volumetric surfaces
  float range_gain{0.0f};          ///< relative intensity change per metre of range around 2 m
  float shiny_fraction{0.0f};      ///< fraction of returns lost to specular reflection near normal incidence
  Relief relief{Relief::smooth};   ///< shape of the micro-relief
  float amplitude_m{0.002f};       ///< relief height (see Relief), metres
  float scale_m{0.1f};             ///< relief horizontal size (stone, tile), metres
  float density{0.0f};             ///< grass: beam stopping rate per metre of layer height, 1/m
  float shake{1.0f};               ///< body-shaking factor for a robot driving on it (1 = asphalt)
  Rgb colour{{128, 128, 128}};     ///< mean camera colour, sRGB
  float colour_variation{0.15f};   ///< relative brightness spread of the texture
};

/** \brief A terrain region: a simple polygon of one class on the ground (world frame, metres).
 * \details Regions are painted in order: where regions overlap, the later one wins; ground outside
 * every region has World::default_class.
 * \ingroup simulation
 */
struct Region {
  int class_index{0};                  ///< index into World::materials
  std::vector<Eigen::Vector2f> polygon; ///< vertices, either orientation, at least 3, not self-intersecting
};

/** \brief Ground elevation over a simple polygon: the plane z = height_m + slope · ((x, y) − origin).
 * \details Elevations are painted in order like regions (the later wins) and are independent of
 * the terrain classes; outside every elevation the ground is at z = 0. A step between neighbouring
 * elevations is a vertical face (a kerb); equal heights along a shared edge join smoothly (a ramp
 * onto a plateau).
 * \ingroup simulation
 */
struct Elevation {
  std::vector<Eigen::Vector2f> polygon;      ///< vertices, at least 3, not self-intersecting
  float height_m{0.0f};                      ///< ground height at `origin`, metres
  Eigen::Vector2f slope{0.0f, 0.0f};         ///< dz/dx, dz/dy (0.05 = 5 % grade)
  Eigen::Vector2f origin{0.0f, 0.0f};        ///< where the plane has height_m, metres

  /** \brief The plane's height at (x, y), inside the polygon or not. */
  float
  heightAt(float x, float y) const noexcept
  {
    return height_m + slope.x() * (x - origin.x()) + slope.y() * (y - origin.y());
  }
};

/** \brief An obstacle shape.
 * \ingroup simulation
 */
enum class Shape : std::uint8_t {
  box,     ///< size (length along yaw, width), rotated by yaw
  cylinder ///< vertical, radius = size.x()
};

/** \brief A solid standing in the world: a wall, bench, tree, bush, car, stone, roof, board.
 * \ingroup simulation
 */
struct Obstacle {
  std::string object_class{"obstacle"}; ///< object class (§6.6), one of World::object_classes
  Shape shape{Shape::box};              ///< box or vertical cylinder
  Eigen::Vector2f centre{0.0f, 0.0f};   ///< centre on the ground, metres
  Eigen::Vector2f size{1.0f, 1.0f};     ///< box: length × width; cylinder: (radius, unused), metres
  float yaw_rad{0.0f};                  ///< box heading, radians
  float z_min_m{0.0f};                  ///< bottom, metres (> 0 for a roof or a tree crown)
  float z_max_m{1.0f};                  ///< top, metres
  float reflectance{0.3f};              ///< NIR reflectance (Lambertian)
  float reflectance_sigma{0.04f};       ///< spread between points
  Rgb colour{{150, 60, 50}};            ///< camera colour
  int checkerboard_squares{0};          ///< > 0: the box's −x face shows a checkerboard of this many squares across (calibration boards)
  int part_of{-1};                      ///< index of an earlier obstacle this one is a part of (a tree's crown, a bench's backrest), -1 for none
};

/** \brief A request for randomly drawn objects of the §6.7 classes (`random_objects` of a world
 * file), realized by simulation::placeRandomObjects() from the simulation seed.
 * \ingroup simulation
 */
struct RandomObjects {
  std::vector<std::string> classes;       ///< object classes (see randomObjectClasses())
  int count_per_class{0};                 ///< objects drawn per class
  Eigen::Vector2f area_min{0.0f, 0.0f};   ///< where their centres may lie (lower corner), metres
  Eigen::Vector2f area_max{0.0f, 0.0f};   ///< (upper corner)
  float clearance_m{0.5f};                ///< least gap between an object and any other obstacle
  float route_clearance_m{1.0f};          ///< least gap between an object and the trajectory, so the robot drives past it
};

/** \brief Where a ray meets the world.
 * \ingroup simulation
 */
struct WorldHit {
  float range{0.0f};                       ///< along the unit ray, metres; infinity for no hit
  int label{no_class};                     ///< terrain class, World::obstacleLabel() for an obstacle, no_class for none
  int region{-1};                          ///< region index for terrain (-1 = default ground)
  int obstacle{-1};                        ///< obstacle index, -1 for terrain
  int object_class{no_class};              ///< obstacle: index into World::object_classes; no_class for terrain
  Eigen::Vector3f point{0.0f, 0.0f, 0.0f}; ///< hit point, world frame
  Eigen::Vector3f normal{0.0f, 0.0f, 1.0f}; ///< unit surface normal at the hit, world frame
};

/** \brief A simulated world: terrain regions with materials, and obstacles (issue 4).
 * \details World frame: x east, y north, z up, metres, ground at z = 0 except where
 * `elevations` raise or tilt it (micro-relief aside). Point
 * labels are terrain class indices 0…K−1 (K = materials.size()) and obstacleLabel() = K for
 * every obstacle, as in the `fx6sim` label map. Read from YAML with io::readWorld().
 * \note Thread safety: const member functions may be called concurrently after finalize().
 * \code
 * simulation::World world = io::readWorld("samples/worlds/campus_loop.yaml");
 * const simulation::WorldHit hit = world.castRay(origin, direction);
 * \endcode
 * \ingroup simulation
 */
struct World {
  std::vector<Material> materials;          ///< one per terrain class; the index is the class index
  int default_class{0};                     ///< class of the ground outside every region
  std::vector<Region> regions;              ///< painted in order
  std::vector<Elevation> elevations;        ///< ground relief, painted in order (empty: flat ground z = 0)
  std::vector<Obstacle> obstacles;          ///< solids; z_min_m, z_max_m are world heights
  std::vector<RandomObjects> random_objects; ///< objects to draw per simulation seed (placeRandomObjects())
  std::vector<std::string> object_classes;  ///< the obstacles' classes (§6.6), in order of first use (finalize())
  std::vector<Eigen::Vector2f> waypoints;   ///< default robot trajectory (may be empty)
  bool closed_loop{false};                  ///< whether the trajectory returns to its first waypoint
  float speed_mps{1.0f};                    ///< default robot speed
  std::uint32_t texture_seed{1};            ///< seed of the per-patch variation
  Eigen::Vector2f map_min{0.0f, 0.0f};      ///< terrain map extent (lower corner), metres
  Eigen::Vector2f map_max{0.0f, 0.0f};      ///< terrain map extent (upper corner), metres
  /// Real photographs of some classes for the camera (`ground_photos` of a world file); null or a
  /// class without photos: the procedural texture. Shared and immutable, so World copies stay cheap.
  std::shared_ptr<const GroundPhotoLibrary> ground_photos;
  /// The camera's exposure, sensor noise and encoding (`camera` of a world file); none: the linear
  /// camera with the lighting's output noise, as worlds without the block have always rendered.
  std::optional<CameraResponse> camera;

  /** \brief The terrain class names followed by `obstacle` (the label map of the points). */
  std::vector<std::string>
  classNames() const;

  /** \brief The object class of obstacle `obstacle`: its index in object_classes (after finalize()). */
  int
  objectClassOf(int obstacle) const
  {
    return obstacle_object_class_[static_cast<std::size_t>(obstacle)];
  }

  /** \brief The object obstacle `obstacle` belongs to: its own index, or that of the obstacle it is
   * a part of (Obstacle::part_of), so that a tree's trunk and crown are one object. */
  int
  instanceOf(int obstacle) const
  {
    const int whole = obstacles[static_cast<std::size_t>(obstacle)].part_of;
    return whole >= 0 ? whole : obstacle;
  }

  /** \brief The label of obstacle points: materials.size(). */
  int
  obstacleLabel() const noexcept
  {
    return static_cast<int>(materials.size());
  }

  /** \brief Checks the world and precomputes region bounds and the patch reflectance offsets.
   * \details Call after editing regions or materials; io::readWorld() calls it.
   * \throws InvalidParameter for no materials, a class index out of range, a polygon with fewer
   * than 3 vertices or self-intersecting, an empty obstacle, or a reflectance outside (0, 1)
   */
  void
  finalize();

  /** \brief The region painted last at (x, y), or -1 for the default ground. */
  int
  regionAt(float x, float y) const;

  /** \brief The terrain class at (x, y). */
  int
  classAt(float x, float y) const
  {
    const int region = regionAt(x, y);
    return region < 0 ? default_class : regions[static_cast<std::size_t>(region)].class_index;
  }

  /** \brief The elevation painted last at (x, y), or -1 where the ground is at z = 0. */
  int
  elevationAt(float x, float y) const;

  /** \brief Height of the ground at (x, y) without micro-relief, metres (0 outside every elevation). */
  float
  groundHeight(float x, float y) const
  {
    const int e = elevationAt(x, y);
    return e < 0 ? 0.0f : elevations[static_cast<std::size_t>(e)].heightAt(x, y);
  }

  /** \brief The lowest ground height of the world (≤ 0; set by finalize()). */
  float
  lowestGround() const noexcept
  {
    return ground_min_;
  }

  /** \brief The reflectance mean of a region's patch (material mean plus the patch offset). */
  float
  patchReflectance(int region) const;

  /** \brief Height of the micro-relief of class `class_index` at (x, y), metres (grass: 0, the
   * blade layer is volumetric and handled by the LiDAR model). Deterministic. */
  float
  reliefHeight(int class_index, float x, float y) const;

  /** \brief Casts a ray against the ground (elevation planes and their vertical steps, no
   * micro-relief) and the obstacles.
   * \details A hit on a step's face has a horizontal normal facing the ray; its label is the class
   * just behind the face. The ray must start above the ground.
   * \param[in] origin world frame, metres
   * \param[in] direction unit vector, world frame
   * \param[in] max_range_m rays are not followed further
   */
  WorldHit
  castRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m = 100.0f) const;

  /** \brief Whether any obstacle blocks the segment from `origin` along `direction` up to
   * `max_range_m` (shadow rays). */
  bool
  occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m) const;

  /** \brief A small world for tests: a 40 m × 40 m square of `class_index` (default 0) with the
   * five default materials and no obstacles. */
  static World
  flat(int class_index = 0);

  /** \brief The five default materials of the dissertation's classes (asphalt, cobblestones,
   * grass, gravel, tiles), tuned toward the real data (docs/simulation.md). */
  static std::vector<Material>
  defaultMaterials();

private:
  void
  buildObstacleGrid();

  void
  buildRegionGrid();

  /** Nearest ground hit within max_range_m (range, normal); infinity for none. */
  float
  intersectGround(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m,
                  Eigen::Vector3f& normal) const;

  /** Range beyond which a ray is above every obstacle (infinity unless it rises). */
  float
  aboveObstacles(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const;

  /** Calls visit(obstacles of the cell) for the obstacle grid cells the ray's ground track
   * crosses, nearest cell first, until visit returns a hit range within the current cell. */
  void
  traverse(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m,
           const std::function<float(const std::vector<int>&)>& visit) const;

  std::vector<Eigen::AlignedBox2f> region_bounds_;
  std::vector<Eigen::AlignedBox2f> elevation_bounds_;
  float ground_min_{0.0f}; // lowest and highest ground height
  float ground_max_{0.0f};
  std::vector<float> patch_reflectance_;
  // Regions by 1 m cells: the candidates of a cell, topmost first; when covered, the last one
  // fills the whole cell, so regionAt() needs no polygon test for it.
  Eigen::Vector2f region_grid_origin_{0.0f, 0.0f};
  int region_grid_cols_{0};
  int region_grid_rows_{0};
  std::vector<std::vector<int>> region_cells_;
  std::vector<std::uint8_t> region_cell_covered_;
  // Obstacles by 2 m cells of their bounding circles, so that a ray tests only those near its path.
  Eigen::Vector2f grid_origin_{0.0f, 0.0f};
  int grid_cols_{0};
  int grid_rows_{0};
  std::vector<std::vector<int>> grid_cells_;
  std::vector<Eigen::Vector2f> yaw_cos_sin_;
  float obstacle_top_{0.0f};
  std::vector<int> obstacle_object_class_;
};

} // namespace pcl_terrain::simulation
