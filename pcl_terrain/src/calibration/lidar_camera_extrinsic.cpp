// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>
#include <pcl_terrain/common/error.h>

#include "point_spread.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

Plane3d
fitPlane(const std::vector<Eigen::Vector3d>& points)
{
  if (points.size() < 3)
    PCL_TERRAIN_THROW(InvalidInput, "fitPlane: " << points.size() << " points; expected at least 3");
  const auto [mean, solver] = calibration_detail::pointSpread(points);
  if (solver.eigenvalues()(1) <= 1e-12 * std::max(1.0, solver.eigenvalues()(2)))
    PCL_TERRAIN_THROW(InvalidInput, "fitPlane: the points are collinear");
  Plane3d plane;
  plane.normal = solver.eigenvectors().col(0).normalized();
  plane.distance = plane.normal.dot(mean);
  if (plane.distance < 0.0) {
    plane.normal = -plane.normal;
    plane.distance = -plane.distance;
  }
  return plane;
}

namespace {
Eigen::Matrix3d
skew(const Eigen::Vector3d& v)
{
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}
} // namespace

ExtrinsicCalibration
calibrateLidarCamera(const std::vector<BoardObservation>& observations, int max_iterations, double min_normal_spread_deg)
{
  if (observations.size() < 3)
    PCL_TERRAIN_THROW(InvalidInput, "calibrateLidarCamera: " << observations.size()
                                                            << " board observations; expected at least 3 with different orientations");
  std::vector<Plane3d> lidar_planes;
  for (std::size_t i = 0; i < observations.size(); ++i) {
    if (observations[i].lidar_points.size() < 3)
      PCL_TERRAIN_THROW(InvalidInput, "calibrateLidarCamera: board " << i << " has " << observations[i].lidar_points.size()
                                                                     << " LiDAR points; expected at least 3");
    lidar_planes.push_back(fitPlane(observations[i].lidar_points));
  }
  // Stage 1a: rotation aligning the LiDAR normals with the camera normals (Kabsch).
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d normals_c = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    h += lidar_planes[i].normal * observations[i].camera_plane.normal.transpose();
    normals_c += observations[i].camera_plane.normal * observations[i].camera_plane.normal.transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(normals_c);
  if (svd.singularValues()(2) < 1e-6 * svd.singularValues()(0) || spread.eigenvalues()(0) < 1e-6)
    PCL_TERRAIN_THROW(InvalidInput, "calibrateLidarCamera: the board normals do not span 3-D; tilt the board differently");
  // eigenvalue 0 / N = mean squared sine of the normals' angle to the plane they best fit.
  const double normal_spread_deg =
      std::asin(std::sqrt(spread.eigenvalues()(0) / static_cast<double>(observations.size()))) * 180.0 / M_PI;
  if (normal_spread_deg < min_normal_spread_deg) {
    const Eigen::Vector3d axis = spread.eigenvectors().col(0);
    PCL_TERRAIN_THROW(InvalidInput, "calibrateLidarCamera: the board normals lie within "
                                        << normal_spread_deg << " deg (RMS) of one plane; expected >= " << min_normal_spread_deg
                                        << " deg: the translation along the camera axis (" << axis.x() << ", " << axis.y()
                                        << ", " << axis.z()
                                        << ") is not determined; tilt the boards (or the sensors) about a second axis");
  }
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  // Stage 1b: translation from the plane distances: n_c · t = d_c − d_l.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const Eigen::Vector3d& n = observations[i].camera_plane.normal;
    // The LiDAR plane's distance, with its normal oriented like the camera's.
    const double sign = (r * lidar_planes[i].normal).dot(n) < 0.0 ? -1.0 : 1.0;
    a += n * n.transpose();
    b += n * (observations[i].camera_plane.distance - sign * lidar_planes[i].distance);
  }
  ExtrinsicCalibration result;
  result.normal_spread_deg = normal_spread_deg;
  result.first_stage.linear() = r;
  result.first_stage.translation() = a.ldlt().solve(b);

  // Stage 2: Gauss–Newton over the point-to-plane residuals, left-multiplied SE(3) increments.
  Eigen::Isometry3d t = result.first_stage;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> jtr = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& observation : observations) {
      const Eigen::Vector3d& n = observation.camera_plane.normal;
      for (const auto& p : observation.lidar_points) {
        const Eigen::Vector3d q = t * p;
        const double residual = n.dot(q) - observation.camera_plane.distance;
        Eigen::Matrix<double, 1, 6> j;
        j.leftCols<3>() = -n.transpose() * skew(q); // rotation part: d(n·(ω×q))/dω
        j.rightCols<3>() = n.transpose();
        jtj += j.transpose() * j;
        jtr += j.transpose() * residual;
      }
    }
    const Eigen::Matrix<double, 6, 1> step = -jtj.ldlt().solve(jtr);
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    const double angle = step.head<3>().norm();
    if (angle > 0.0)
      delta.linear() = Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix();
    delta.translation() = step.tail<3>();
    t = delta * t;
    result.iterations = iteration + 1;
    if (step.norm() < 1e-12)
      break;
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& observation : observations)
    for (const auto& p : observation.lidar_points) {
      const double residual = observation.camera_plane.normal.dot(t * p) - observation.camera_plane.distance;
      sum += residual * residual;
      ++count;
    }
  result.rms_point_to_plane_m = std::sqrt(sum / static_cast<double>(count));
  result.camera_T_lidar = t;
  return result;
}

CameraMounting
cameraMounting(const Eigen::Isometry3d& camera_T_lidar)
{
  constexpr double rad_to_deg = 180.0 / M_PI;
  Eigen::Matrix3d optical_R_body;
  optical_R_body << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  const Eigen::Isometry3d lidar_T_camera = camera_T_lidar.inverse();
  const Eigen::Matrix3d r = lidar_T_camera.linear() * optical_R_body;
  CameraMounting mounting;
  mounting.translation_m = lidar_T_camera.translation();
  mounting.roll_deg = std::atan2(r(2, 1), r(2, 2)) * rad_to_deg;
  mounting.pitch_deg = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) * rad_to_deg;
  mounting.yaw_deg = std::atan2(r(1, 0), r(0, 0)) * rad_to_deg;
  return mounting;
}

double
rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b)
{
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * 180.0 / M_PI;
}

} // namespace pcl_terrain
