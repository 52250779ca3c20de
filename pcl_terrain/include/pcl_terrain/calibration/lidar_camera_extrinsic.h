// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace pcl_terrain {

/** \brief A plane n · x = d (unit normal n, distance d ≥ 0 from the origin), metres. */
struct Plane3d {
  Eigen::Vector3d normal{0.0, 0.0, 1.0};
  double distance{0.0};
};

/** \brief One calibration pose of the checkerboard: its plane in the camera frame (from the
 * board's detected pose) and its points in the LiDAR frame (selected by a box or by hand). */
struct BoardObservation {
  Plane3d camera_plane;
  std::vector<Eigen::Vector3d> lidar_points;
};

/** \brief Result of the extrinsic calibration. */
struct ExtrinsicCalibration {
  Eigen::Isometry3d camera_T_lidar{Eigen::Isometry3d::Identity()}; ///< after the second stage
  Eigen::Isometry3d first_stage{Eigen::Isometry3d::Identity()};    ///< closed-form estimate
  double rms_point_to_plane_m{0.0}; ///< RMS distance of the transformed LiDAR points to the camera planes
  int iterations{0};                ///< Gauss–Newton iterations of the second stage
  /** \brief RMS angle of the camera-frame board normals out of their best-fitting plane, degrees:
   * how well the translation across that plane is determined (0 for boards turned about one axis). */
  double normal_spread_deg{0.0};
};

/** \brief Where the camera sits in the LiDAR frame, as a person reads a mounting: position and
 * roll, pitch, yaw of the camera's body axes (x along the optical axis, y left, z up, as the
 * LiDAR's), so that a camera looking the LiDAR's way has roll = pitch = yaw = 0.
 * \ingroup calibration */
struct CameraMounting {
  Eigen::Vector3d translation_m{Eigen::Vector3d::Zero()}; ///< camera origin in the LiDAR frame, metres
  double roll_deg{0.0};                                   ///< about the body x axis (optical axis)
  double pitch_deg{0.0};                                  ///< about body y (positive: looking down)
  double yaw_deg{0.0};                                    ///< about body z (positive: looking left)
};

/** \brief The mounting (CameraMounting) of a camera_T_lidar (camera = optical frame: x right,
 * y down, z forward). Z-Y-X Euler angles of lidar_T_camera · optical_R_body. \ingroup calibration */
CameraMounting
cameraMounting(const Eigen::Isometry3d& camera_T_lidar);

/** \brief Angle of the rotation between two poses' orientations, degrees (0 to 180). \ingroup calibration */
double
rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/** \brief Least-squares plane through points (smallest eigenvector of their covariance), oriented so
 * that d ≥ 0. \throws InvalidInput for fewer than 3 points or collinear points \ingroup calibration */
Plane3d
fitPlane(const std::vector<Eigen::Vector3d>& points);

/** \brief LiDAR–camera extrinsic calibration by the two-stage method of Unnikrishnan and Hebert
 * (2005), §4.5.
 * \details Stage 1 (closed form): the rotation R minimizing Σ‖n_c − R n_l‖² over the board
 * normals (Kabsch / SVD), then the translation t minimizing Σ (n_cᵀ t − (d_c − d_l))² (the
 * distances from the camera origin to each plane). Stage 2: Gauss–Newton on SE(3) over all
 * point-to-plane residuals n_cᵀ (R p + t) − d_c, started at stage 1.
 * \note At least three boards with linearly independent normals are needed; a wider spread of
 * orientations gives a better-conditioned translation. Boards that only turn about one axis (upright
 * boards turned about the vertical) leave the translation along that axis undetermined, however
 * many there are: tilt the boards, or the sensors, about a second axis.
 * \param[in] observations the boards, each seen by both sensors
 * \param[in] max_iterations Gauss–Newton iterations at most
 * \param[in] min_normal_spread_deg smallest accepted ExtrinsicCalibration::normal_spread_deg
 * \throws InvalidInput for fewer than 3 observations, a board with fewer than 3 points, normals
 * that do not span 3-D, or a normal spread below min_normal_spread_deg (naming the axis)
 * \ingroup calibration
 */
ExtrinsicCalibration
calibrateLidarCamera(const std::vector<BoardObservation>& observations, int max_iterations = 50,
                     double min_normal_spread_deg = 2.0);

} // namespace pcl_terrain
