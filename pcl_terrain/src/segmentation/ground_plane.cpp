// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/segmentation/ground_plane.h>

#include <cmath>

namespace pcl_terrain {

GroundPlane
GroundPlane::fromCoefficients(const Eigen::Vector4f& coefficients)
{
  const float norm = coefficients.head<3>().norm();
  if (!coefficients.allFinite() || !(norm > 0.0f))
    PCL_TERRAIN_THROW(InvalidInput, "plane coefficients (" << coefficients.transpose()
                                                           << ") do not describe a plane");
  // a·p + e = 0  ⇔  n·p = d with n = (a, b, c)/|·| and d = −e/|·|; flip to make d ≥ 0.
  GroundPlane plane;
  plane.normal = coefficients.head<3>() / norm;
  plane.distance = -coefficients[3] / norm;
  if (plane.distance < 0.0f) {
    plane.normal = -plane.normal;
    plane.distance = -plane.distance;
  }
  return plane;
}

GroundPlane
GroundPlane::fromMounting(float height_m, float pitch_rad, float roll_rad)
{
  // world_R_sensor = Ry(pitch) · Rx(roll); the up vector seen from the sensor is its transpose
  // applied to world z, and the normal towards the ground is minus that.
  const Eigen::Matrix3f world_R_sensor =
      (Eigen::AngleAxisf(pitch_rad, Eigen::Vector3f::UnitY()) *
       Eigen::AngleAxisf(roll_rad, Eigen::Vector3f::UnitX()))
          .toRotationMatrix();
  GroundPlane plane;
  plane.normal = -(world_R_sensor.transpose() * Eigen::Vector3f::UnitZ());
  plane.distance = height_m;
  return plane;
}

Eigen::Isometry3f
GroundPlane::groundFromSensor() const
{
  const Eigen::Vector3f up = -normal.normalized();
  Eigen::Vector3f forward = Eigen::Vector3f::UnitX() - Eigen::Vector3f::UnitX().dot(up) * up;
  if (forward.norm() < 1e-3f)
    forward = -Eigen::Vector3f::UnitZ() + Eigen::Vector3f::UnitZ().dot(up) * up;
  forward.normalize();
  const Eigen::Vector3f left = up.cross(forward);

  Eigen::Isometry3f ground_T_sensor = Eigen::Isometry3f::Identity();
  ground_T_sensor.linear().row(0) = forward.transpose();
  ground_T_sensor.linear().row(1) = left.transpose();
  ground_T_sensor.linear().row(2) = up.transpose();
  ground_T_sensor.translation() = -(ground_T_sensor.linear() * (distance * normal.normalized()));
  return ground_T_sensor;
}

} // namespace pcl_terrain
