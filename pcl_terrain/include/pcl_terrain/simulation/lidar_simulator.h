// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/simulation/world.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief What the simulated LiDAR is: its beam directions and its measurement model.
 * \details The core library does not know the FX6's mirror model: the directions are data. The
 * `pcl_terrain simulate` command fills them from fx6::ScanGeometry (29 × 59 over 50° × 60°,
 * §3.2.2); angularGrid() gives the regular grid of scanScene() for tests without the grabber.
 * \ingroup simulation
 */
struct LidarModel {
  int rows{59};                               ///< organized cloud height
  int columns{29};                            ///< organized cloud width
  /** \brief Unit beam direction per point in laser3d (x fwd, y left, z up), row-major
   * (index = row · columns + column), rows × columns entries. */
  std::vector<Eigen::Vector3f> directions;
  /** \brief Further scan patterns, each a direction list like `directions` (which is pattern 0):
   * the FX6 alternates two XY patterns frame by frame (FX6_PROTOCOL.md), so its model has one
   * here. Empty: one pattern. */
  std::vector<std::vector<Eigen::Vector3f>> extra_patterns;
  float min_range_m{0.1f};                    ///< FX6: 0.1 m
  float max_range_m{16.0f};                   ///< FX6: 16 m; farther surfaces give no return
  float range_noise_m{0.008f};                ///< standard deviation of the range noise
  float range_quantum_m{0.004f};              ///< range resolution (FX6 protocol: 4 mm); 0 = none
  float intensity_noise{0.01f};               ///< additive intensity noise (standard deviation)
  int intensity_bits{12};                     ///< intensities are quantised to 2^bits levels in [0, 1)
  float detection_threshold{0.015f};          ///< weaker returns are lost (no return)
  float dropout_fraction{0.01f};              ///< returns lost at random (intensity 0)
  float outlier_fraction{0.008f};             ///< spurious points at a random range along the beam

  /** \brief A regular angular grid like scanScene(): column 0 looks left, row 0 up. */
  static LidarModel
  angularGrid(int rows = 59, int columns = 29, float horizontal_fov_deg = 50.0f, float vertical_fov_deg = 60.0f);

  /** \brief Number of scan patterns: 1 + extra_patterns.size(). */
  std::size_t
  patternCount() const noexcept
  {
    return 1 + extra_patterns.size();
  }

  /** \brief The directions of pattern `index` (0 = `directions`); index < patternCount(). */
  const std::vector<Eigen::Vector3f>&
  pattern(std::size_t index) const
  {
    return index == 0 ? directions : extra_patterns[index - 1];
  }

  /** \brief Throws InvalidParameter naming the first invalid field. */
  void
  validate() const;
};

/** \brief Why a pixel has the value it has (for tests and statistics).
 * \ingroup simulation
 */
enum class ReturnKind : std::uint8_t {
  valid = 0,    ///< a measured surface point
  no_return,    ///< nothing within max_range_m (too far / sky)
  too_weak,     ///< below the detection threshold (dark at long range)
  too_shiny,    ///< specular reflection near normal incidence
  dropout,      ///< lost at random
  outlier       ///< spurious point at a random range
};

/** \brief One simulated scan.
 * \ingroup simulation
 */
struct LidarScan {
  /** \brief Organized cloud (columns × rows) in laser3d; invalid returns are NaN with intensity
   * 0 (as the FX6 grabber delivers them). */
  pcl::PointCloud<pcl::PointXYZI> cloud;
  /** \brief True class per point (World labels), no_class for invalid returns and outliers. */
  std::vector<int> labels;
  /** \brief Object class per obstacle point (index into World::object_classes: wall, bench,
   * tree, …, §6.6), no_class for terrain, invalid returns and outliers. */
  std::vector<int> objects;
  /** \brief The object each obstacle point belongs to (World::instanceOf() of the obstacle hit),
   * -1 for terrain, invalid returns and outliers. */
  std::vector<int> instances;
  /** \brief What each pixel is. */
  std::vector<ReturnKind> kinds;
};

/** \brief Ray-casts the LiDAR's beams into a World with materials, micro-relief and noise.
 * \details Per beam: the nearest of the obstacles and the ground, then the micro-relief (the range
 * is corrected by the relief height over the sine of the grazing angle; grass stops the beam
 * inside its blade layer with an exponential free path), then the intensity of Material
 * (reflectance by patch and point, cos^k incidence law, range gain), noise, quantisation and the
 * invalid-return kinds of ReturnKind. Every beam draws the same number of random numbers so that
 * one pixel's fate does not shift the others' noise.
 * \note Deterministic: the same world, model, pose and seed give the same scan. Thread safety:
 * scan() is const and may run concurrently.
 * \code
 * simulation::LidarSimulator lidar(world, simulation::LidarModel::angularGrid());
 * const simulation::LidarScan scan = lidar.scan(world_T_lidar, 42);
 * \endcode
 * \ingroup simulation
 */
class LidarSimulator {
public:
  /** \brief Keeps a reference to `world` (it must outlive the simulator).
   * \throws InvalidParameter if the model is invalid */
  LidarSimulator(const World& world, LidarModel model);

  /** \brief Simulates one scan from the pose `world_T_lidar` with scan pattern `pattern`.
   * \throws InvalidParameter if pattern >= model().patternCount() */
  LidarScan
  scan(const Eigen::Isometry3f& world_T_lidar, std::uint32_t seed, std::size_t pattern = 0) const;

  /** \brief The model. */
  const LidarModel&
  model() const noexcept
  {
    return model_;
  }

private:
  const World& world_;
  LidarModel model_;
};

} // namespace pcl_terrain::simulation
