// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief A rectangle of one terrain class on the ground plane (ground frame, metres). */
struct TerrainPatch {
  float x_min, x_max, y_min, y_max;
  int class_index; ///< index into SyntheticScene::class_names
};

/** \brief An axis-aligned box standing on (or above) the ground (ground frame, metres). */
struct BoxObstacle {
  Eigen::Vector3f min_corner;
  Eigen::Vector3f max_corner;
};

/** \brief Near-infrared reflectance of a surface: intensity ~ N(mean, sigma) · cos-like falloff
 * with the angle of incidence, clamped to (0, 1]. */
struct Reflectance {
  float mean;
  float sigma;
  float roughness_m; ///< standard deviation of the surface height, metres
};

/** \brief A flat world of terrain patches and boxes, for sensor-geometry tests and benchmarks.
 * \details Deliberately small: the full terrain-world simulator (materials, cameras, drives)
 * builds on the same ray casting. Ground outside every patch has class `background_class`.
 */
struct SyntheticScene {
  std::vector<std::string> class_names;      ///< terrain classes; obstacles get index size()
  std::vector<Reflectance> class_reflectance; ///< one per class
  Reflectance obstacle_reflectance{0.35f, 0.05f, 0.0f};
  std::vector<TerrainPatch> patches;
  std::vector<BoxObstacle> boxes;
  int background_class{0};

  /** \brief The five classes of the dissertation in bands across the view, a bench-sized box and
   * a wall segment. */
  static SyntheticScene
  campusPatch();
};

/** \brief Where a ray meets the scene. */
struct RayHit {
  /** \brief Distance along the unit ray, metres; infinity when nothing is hit. */
  float range;
  /** \brief Class of the surface hit: a terrain class, class_names.size() for an obstacle,
   * no_class for nothing. */
  int label;
  /** \brief Reflectance of the surface hit. */
  Reflectance reflectance;
};

/** \brief Casts one ray into the scene: the nearest of the ground plane z = 0 and the boxes.
 * \param[in] origin ray origin in the ground frame, metres
 * \param[in] direction unit direction in the ground frame
 */
RayHit
castRay(const SyntheticScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction);

/** \brief How the scene is sampled: a regular angular grid like the FX6's 29 × 59 points over
 * 50° × 60° (§3.2.2), with its range limits, noise, invalid returns and spurious outliers.
 */
struct AngularScanOptions {
  int columns{29};                ///< points across, spanning the horizontal field of view
  int rows{59};                   ///< points down, spanning the vertical field of view
  float horizontal_fov_deg{50.0f};
  float vertical_fov_deg{60.0f};
  float min_range_m{0.1f};
  float max_range_m{16.0f};
  float range_noise_m{0.01f};     ///< standard deviation of the range noise
  float invalid_fraction{0.02f};  ///< returns reported with intensity 0 (shiny or lost)
  float outlier_fraction{0.01f};  ///< spurious points at a random range along the beam
  SensorMounting mounting{0.5f, 0.436332f, 0.0f}; ///< 0.5 m high, 25° down (data set II, §5.4)
  std::uint32_t seed{1};
};

/** \brief One scan of the scene. */
struct SyntheticFrame {
  /** \brief Organized (width = columns, height = rows) cloud in the sensor frame (x forward,
   * y left, z up); no return = NaN point with intensity 0. */
  pcl::PointCloud<pcl::PointXYZI> cloud;
  /** \brief True class per point: a terrain class, class_names.size() for obstacles, no_class
   * for no return, invalid returns and outliers. */
  std::vector<int> labels;
  /** \brief The true sensor→ground transform. */
  Eigen::Isometry3f ground_T_sensor;
};

/** \brief Casts the rays of one scan into the scene. Deterministic for a given seed. */
SyntheticFrame
scanScene(const SyntheticScene& scene, const AngularScanOptions& options = {});

} // namespace pcl_terrain::simulation
