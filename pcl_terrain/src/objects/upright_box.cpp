// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/objects/upright_box.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

std::array<Eigen::Vector2f, 4>
UprightBox::footprint() const
{
  const Eigen::Vector2f axis(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2f normal(-axis.y(), axis.x());
  const Eigen::Vector2f along = 0.5f * length_m * axis;
  const Eigen::Vector2f across = 0.5f * width_m * normal;
  return {centre - along - across, centre + along - across, centre + along + across, centre - along + across};
}

std::array<Eigen::Vector2d, 4>
UprightBox::footprintIn(const Eigen::Isometry3d& map_T_ground) const
{
  std::array<Eigen::Vector2d, 4> corners_map;
  const auto corners_ground = footprint();
  for (std::size_t i = 0; i < corners_ground.size(); ++i)
    corners_map[i] = (map_T_ground * Eigen::Vector3d(corners_ground[i].x(), corners_ground[i].y(), 0.0)).head<2>();
  return corners_map;
}

std::array<Eigen::Vector3f, 8>
UprightBox::corners() const
{
  std::array<Eigen::Vector3f, 8> corners_ground;
  const auto base = footprint();
  for (std::size_t i = 0; i < base.size(); ++i) {
    corners_ground[i] = {base[i].x(), base[i].y(), 0.0f};
    corners_ground[i + 4] = {base[i].x(), base[i].y(), height_m};
  }
  return corners_ground;
}

UprightBox
fitUprightBox(const std::vector<Eigen::Vector3f>& points_ground)
{
  if (points_ground.empty())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fitUprightBox] the cluster has 0 points; expected at least 1");
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < points_ground.size(); ++i) {
    if (!points_ground[i].allFinite())
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::fitUprightBox] point " << i << " = ("
                                          << points_ground[i].transpose() << ") is not finite; expected finite coordinates");
    mean += points_ground[i].head<2>().cast<double>();
  }
  mean /= static_cast<double>(points_ground.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& point : points_ground) {
    const Eigen::Vector2d d = point.head<2>().cast<double>() - mean;
    covariance += d * d.transpose();
  }

  // Eigenvalues ascending: the last eigenvector is the first principal axis. A zero covariance
  // (one point) gives the x axis.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  Eigen::Vector2d axis = solver.eigenvectors().col(1);
  if (covariance.isZero(0.0))
    axis = Eigen::Vector2d::UnitX();
  if (axis.x() < 0.0 || (axis.x() == 0.0 && axis.y() < 0.0))
    axis = -axis;
  const Eigen::Vector2d normal(-axis.y(), axis.x());

  double along_min = std::numeric_limits<double>::infinity(), along_max = -along_min;
  double across_min = along_min, across_max = -along_min;
  float top = -std::numeric_limits<float>::infinity();
  for (const auto& point : points_ground) {
    const Eigen::Vector2d d = point.head<2>().cast<double>() - mean;
    along_min = std::min(along_min, d.dot(axis));
    along_max = std::max(along_max, d.dot(axis));
    across_min = std::min(across_min, d.dot(normal));
    across_max = std::max(across_max, d.dot(normal));
    top = std::max(top, point.z());
  }
  UprightBox box;
  box.centre = (mean + 0.5 * (along_min + along_max) * axis + 0.5 * (across_min + across_max) * normal).cast<float>();
  box.yaw_rad = static_cast<float>(std::atan2(axis.y(), axis.x()));
  box.length_m = static_cast<float>(along_max - along_min);
  box.width_m = static_cast<float>(across_max - across_min);
  box.height_m = std::max(top, 0.0f);
  return box;
}

std::array<std::optional<Eigen::Vector2d>, 8>
projectUprightBox(const UprightBox& box, const CameraModel& camera, const Eigen::Isometry3f& ground_T_lidar)
{
  const Eigen::Isometry3d lidar_T_ground = ground_T_lidar.inverse().cast<double>();
  std::array<std::optional<Eigen::Vector2d>, 8> pixels;
  const auto corners_ground = box.corners();
  for (std::size_t i = 0; i < corners_ground.size(); ++i)
    pixels[i] = camera.projectLidar(lidar_T_ground * corners_ground[i].cast<double>());
  return pixels;
}

} // namespace pcl_terrain
