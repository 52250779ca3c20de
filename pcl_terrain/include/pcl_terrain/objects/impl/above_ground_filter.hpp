// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/objects/above_ground_filter.h>

#include <pcl/common/point_tests.h>

#include <cmath>

namespace pcl_terrain {

template <typename PointT>
void
AboveGroundFilter<PointT>::setMinHeight(float height_m)
{
  if (!std::isfinite(height_m))
    check::detail::fail("pcl_terrain::AboveGroundFilter::setMinHeight", "min_height", height_m, "a finite value");
  min_height_ = height_m;
}

template <typename PointT>
void
AboveGroundFilter<PointT>::applyFilter(pcl::Indices& indices)
{
  const auto& cloud = *this->input_;
  // Only the height is needed: the last row of the transform.
  const Eigen::Vector3f up = ground_T_sensor_.linear().row(2).transpose();
  const float offset = ground_T_sensor_.translation().z();
  indices.clear();
  indices.reserve(this->indices_->size());
  this->removed_indices_->clear();
  for (const auto index : *this->indices_) {
    const PointT& point = cloud[index];
    const bool above = pcl::isXYZFinite(point) && up.dot(point.getVector3fMap()) + offset > min_height_;
    if (above != this->negative_)
      indices.push_back(index);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(index);
  }
}

} // namespace pcl_terrain
