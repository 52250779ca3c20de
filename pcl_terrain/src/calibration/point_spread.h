// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private to the calibration sources: the mean and principal axes of a point set.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <vector>

namespace pcl_terrain::calibration_detail {

/** The centroid of points and the eigen-decomposition of their scatter matrix (eigenvalues
 * ascending: column 0 is the normal of the best plane, column 2 the longest direction). */
struct PointSpread {
  Eigen::Vector3d mean;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes;
};

/** \pre points is not empty */
inline PointSpread
pointSpread(const std::vector<Eigen::Vector3d>& points)
{
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
    scatter += (p - mean) * (p - mean).transpose();
  return {mean, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter)};
}

} // namespace pcl_terrain::calibration_detail
