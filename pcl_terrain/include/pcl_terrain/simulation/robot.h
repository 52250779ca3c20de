// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/simulation/world.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

namespace pcl_terrain::simulation {

/** \brief A planar pose: x, y in metres, yaw in radians (counter-clockwise from +x).
 * \ingroup simulation
 */
struct Pose2 {
  double x{0.0};   ///< metres
  double y{0.0};   ///< metres
  double yaw{0.0}; ///< radians
};

/** \brief A path through waypoints, parameterised by arc length.
 * \details The robot drives the polyline with its corners cut: the pose at s is the mean of the
 * polyline points at s − 0.5 m and s + 0.5 m (a 1 m chamfer at a right-angled corner), and the
 * heading is the tangent of that path, so that position and heading agree (the odometry
 * integrates the one along the other).
 * \ingroup simulation
 */
class Trajectory {
public:
  /** \brief Builds the path.
   * \param[in] waypoints at least 2, consecutive ones distinct (world frame, metres)
   * \param[in] closed whether the path returns from the last waypoint to the first
   * \throws InvalidParameter for fewer than 2 waypoints or a zero-length segment
   */
  Trajectory(std::vector<Eigen::Vector2d> waypoints, bool closed);

  /** \brief Total length, metres. */
  double
  length() const noexcept
  {
    return cumulative_.back();
  }

  /** \brief Position at arc length s (clamped to [0, length()]; wrapped for a closed path). */
  Eigen::Vector2d
  position(double s) const;

  /** \brief Pose at arc length s on the corner-cut path (see the class details). */
  Pose2
  pose(double s) const;

  /** \brief Position at arc length s on the corner-cut path. */
  Eigen::Vector2d
  smoothedPosition(double s) const;

  /** \brief Whether the path is closed. */
  bool
  closed() const noexcept
  {
    return closed_;
  }

private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_;
  bool closed_;
};

/** \brief Robot motion, body shaking and odometry noise.
 * \details Shaking: pitch and roll are AR(1) processes with standard deviations
 * `shake_pitch_rad`, `shake_roll_rad` and correlation time `shake_time_s`, scaled by the
 * Material::shake of the terrain under the robot (cobblestones shake harder than asphalt).
 * Odometry: wheel encoders measure the distance with a scale error drawn once per drive
 * (N(0, wheel_scale_sigma)) and white noise `wheel_noise_m_per_sqrt_m` · √ds per step; a compass
 * gives the heading with a bias drawn once (N(0, compass_bias_rad)) and white noise
 * `compass_noise_rad`. Dead reckoning integrates both, so the position error grows with the
 * distance driven: along the track by about wheel_scale_sigma · distance, across by about
 * compass_bias · distance.
 * Ground: the robot stands on World::groundHeight() — its frame's z is the mean of the heights
 * under its four wheels (wheel_base_m × track_m around the centre), pitch and roll follow their
 * differences (a slope tilts it, a kerb under the front wheels lifts the nose), shaking comes on top.
 * \ingroup simulation
 */
struct RobotParameters {
  double speed_mps{1.0};                ///< driving speed
  double rate_hz{8.0};                  ///< frame rate (FX6: 8 or 16 Hz)
  double shake_pitch_rad{0.006};        ///< pitch shaking on asphalt (shake = 1)
  double shake_roll_rad{0.004};         ///< roll shaking on asphalt
  double shake_time_s{0.2};             ///< correlation time of the shaking
  double wheel_scale_sigma{0.01};       ///< wheel-encoder scale error, relative
  double wheel_noise_m_per_sqrt_m{0.005}; ///< wheel-encoder random walk
  double compass_bias_rad{0.015};       ///< compass bias standard deviation
  double compass_noise_rad{0.01};       ///< compass white noise
  double wheel_base_m{0.6};             ///< distance between front and rear wheels
  double track_m{0.5};                  ///< distance between left and right wheels

  /** \brief Throws InvalidParameter naming the first invalid field. */
  void
  validate() const;
};

/** \brief Where the sensors sit on the robot (robot frame: on the ground under the robot's
 * centre, x forward, y left, z up).
 * \ingroup simulation
 */
struct SensorRig {
  /** \brief LiDAR 0.5 m above the ground, 0.3 m ahead, pitched 25° down (data set II, §5.4). */
  Eigen::Isometry3d robot_T_lidar{lidarMounting(0.3, 0.5, 25.0)};
  /** \brief Camera (OpenCV optical frame) 0.2 m above the LiDAR, pitched 25° down. */
  Eigen::Isometry3d robot_T_camera{cameraMounting(0.3, 0.7, 25.0)};

  /** \brief laser3d at (forward_m, 0, height_m), pitched down by pitch_deg. */
  static Eigen::Isometry3d
  lidarMounting(double forward_m, double height_m, double pitch_deg);

  /** \brief An OpenCV camera frame (x right, y down, z optical axis) at (forward_m, 0,
   * height_m), looking forward pitched down by pitch_deg. */
  static Eigen::Isometry3d
  cameraMounting(double forward_m, double height_m, double pitch_deg);

  /** \brief camera_T_lidar = robot_T_camera⁻¹ · robot_T_lidar. */
  Eigen::Isometry3d
  cameraTLidar() const
  {
    return robot_T_camera.inverse() * robot_T_lidar;
  }
};

/** \brief The robot's state at one frame.
 * \ingroup simulation
 */
struct RobotState {
  double stamp_s{0.0};                                             ///< time since start
  double distance_m{0.0};                                          ///< arc length driven
  Pose2 true_pose;                                                 ///< planar ground truth
  Eigen::Isometry3d world_T_robot{Eigen::Isometry3d::Identity()};  ///< with body shaking
  Pose2 odometry;                                                  ///< dead reckoning, starting at the true pose
};

/** \brief Drives a robot along a trajectory, one frame period per step.
 * \details Deterministic for a seed. The odometry frame coincides with the world frame at the
 * first state.
 * \code
 * simulation::RobotSimulator robot(world, trajectory, parameters, 42);
 * for (int i = 0; i < 100; ++i) { const auto state = robot.state(); robot.step(); }
 * \endcode
 * \ingroup simulation
 */
class RobotSimulator {
public:
  /** \brief Keeps a reference to `world` (for the terrain under the robot).
   * \throws InvalidParameter if the parameters are invalid */
  RobotSimulator(const World& world, Trajectory trajectory, RobotParameters parameters, std::uint32_t seed);

  /** \brief The current state. */
  const RobotState&
  state() const noexcept
  {
    return state_;
  }

  /** \brief Advances by one frame period (1 / rate_hz). */
  void
  step();

  /** \brief Whether an open path has been driven to its end. */
  bool
  finished() const noexcept
  {
    return !trajectory_.closed() && state_.distance_m >= trajectory_.length();
  }

  /** \brief The trajectory. */
  const Trajectory&
  trajectory() const noexcept
  {
    return trajectory_;
  }

private:
  void
  updateBody();

  const World& world_;
  Trajectory trajectory_;
  RobotParameters parameters_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double wheel_scale_{1.0};
  double compass_bias_{0.0};
  double pitch_{0.0};
  double roll_{0.0};
  RobotState state_;
};

} // namespace pcl_terrain::simulation
