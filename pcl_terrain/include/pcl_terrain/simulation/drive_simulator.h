// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/simulation/camera_renderer.h>
#include <pcl_terrain/simulation/lidar_simulator.h>
#include <pcl_terrain/simulation/robot.h>
#include <pcl_terrain/simulation/world.h>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <memory>
#include <optional>

namespace pcl_terrain::simulation {

/** \brief Everything a simulated drive needs besides the world and the trajectory.
 * \ingroup simulation
 */
struct DriveSimulationParameters {
  RobotParameters robot;                ///< speed, rate, shaking, odometry noise
  SensorRig rig;                        ///< sensor mounting on the robot
  LidarModel lidar{LidarModel::angularGrid()}; ///< beam directions and measurement model
  CameraModel camera{defaultCamera()};  ///< intrinsics and distortion (camera_T_lidar is set from rig)
  bool with_camera{true};               ///< render images
  std::size_t image_every{1};           ///< render only every n-th frame (the others have empty images)
  Lighting lighting{Lighting::midday};  ///< §4.6 setting
  unsigned camera_threads{1};           ///< threads of CameraRenderer::render() (the images do not depend on it)
  std::uint32_t seed{1};                ///< seed of every random draw
  /** \brief Frames to simulate; 0 = the whole trajectory (one lap of a closed one). */
  std::size_t frames{0};

  /** \brief 640 × 480, f = 500 px, mild barrel distortion (k1 = −0.12, k2 = 0.03). */
  static CameraModel
  defaultCamera();
};

/** \brief One simulated frame.
 * \ingroup simulation
 */
struct SimulatedFrame {
  std::size_t index{0};                                            ///< 0-based
  RobotState robot;                                                ///< true pose, odometry, stamp
  Eigen::Isometry3d world_T_lidar{Eigen::Isometry3d::Identity()};  ///< true LiDAR pose
  std::size_t scan_pattern{0};                                     ///< LidarModel pattern of this scan: index mod patternCount()
  LidarScan scan;                                                  ///< cloud, labels, return kinds
  CameraImage camera;                                              ///< empty mats without camera
};

/** \brief Drives a robot through a world and simulates its LiDAR and camera, frame by frame.
 * \details Scan patterns alternate like the sensor's: frame k is scanned with pattern
 * k mod LidarModel::patternCount(). Deterministic: the random streams of the robot, of each scan and of each image are
 * derived from the seed and the frame index, so frame k is the same whichever frames were
 * simulated before.
 * \code
 * simulation::DriveSimulator simulator(world, trajectory, parameters);
 * while (!simulator.done()) { const auto frame = simulator.next(); write(frame); }
 * \endcode
 * \ingroup simulation
 */
class DriveSimulator {
public:
  /** \brief Keeps a reference to `world`.
   * \throws InvalidParameter for invalid parameters */
  DriveSimulator(const World& world, Trajectory trajectory, DriveSimulationParameters parameters);

  /** \brief Number of frames this drive has. */
  std::size_t
  frameCount() const noexcept
  {
    return frame_count_;
  }

  /** \brief Whether every frame was produced. */
  bool
  done() const noexcept
  {
    return next_index_ >= frame_count_;
  }

  /** \brief Simulates the next frame.
   * \throws InvalidParameter if done() */
  SimulatedFrame
  next();

  /** \brief The camera model with camera_T_lidar of the rig. */
  const CameraModel&
  camera() const noexcept
  {
    return parameters_.camera;
  }

  /** \brief The parameters (camera_T_lidar filled in). */
  const DriveSimulationParameters&
  parameters() const noexcept
  {
    return parameters_;
  }

private:
  const World& world_;
  DriveSimulationParameters parameters_;
  RobotSimulator robot_;
  LidarSimulator lidar_;
  std::unique_ptr<CameraRenderer> renderer_;
  std::size_t frame_count_{0};
  std::size_t next_index_{0};
};

/** \brief The world's own trajectory: its waypoints, closed when the world is a closed loop.
 * \throws InvalidInput for a world with fewer than two waypoints
 * \ingroup simulation
 */
Trajectory
worldTrajectory(const World& world);

/** \brief The true terrain class of the world on a raster: CV_8UC1, row 0 = largest y (north
 * up), column 0 = world.map_min.x(), cell (row, col) centred at (x0 + (col + ½)·res,
 * y1 − (row + ½)·res); 255 is never written (every cell has a class).
 * \ingroup simulation
 */
cv::Mat
rasterizeTerrain(const World& world, double resolution_m);

/** \brief The true elevation of the world on the raster of rasterizeTerrain(): CV_32FC1, the height
 * of the highest obstacle top over each cell's centre above the ground there, metres; 0 where no
 * obstacle stands (the ground itself, kerbs and ramps included, is height 0).
 * \details This is what the elevation layer of a map (§6.4) estimates: h above the local ground
 * plane, an obstacle where h > τ. Only solids that reach down to the ground count: one whose
 * bottom is more than `overhang_clearance_m` above the ground (a roof, a tree crown) is an
 * overhang the robot passes under, and the FX6, pitched down, does not see it either.
 * \param[in] resolution_m cell side, metres
 * \param[in] overhang_clearance_m bottoms higher than this above the ground do not count, metres (1 m:
 * bench seats count, the campus roof at 2.4 m and the crowns do not)
 * \throws InvalidParameter for resolution_m ≤ 0
 * \ingroup simulation
 */
cv::Mat
rasterizeElevation(const World& world, double resolution_m, float overhang_clearance_m = 1.0f);

/** \brief A seed for stream `stream` of frame `index` (a fixed integer mix of the three).
 * \ingroup simulation */
std::uint32_t
deriveSeed(std::uint32_t seed, std::uint64_t index, std::uint32_t stream);

} // namespace pcl_terrain::simulation
