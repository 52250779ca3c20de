// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/filters/invalid_return_filter.h>

#include <pcl/common/point_tests.h>
#include <pcl/point_types.h>

namespace pcl_terrain {

namespace detail {
template <typename PointT>
bool
hasPositiveIntensity(const PointT& point)
{
  if constexpr (pcl::traits::has_intensity_v<PointT>)
    return point.intensity > 0.0f; // false for NaN too
  else
    return true;
}
} // namespace detail

template <typename PointT>
void
InvalidReturnFilter<PointT>::applyFilter(pcl::Indices& indices)
{
  const auto& cloud = *this->input_;
  indices.clear();
  indices.reserve(this->indices_->size());
  this->removed_indices_->clear();
  for (const auto index : *this->indices_) {
    const PointT& point = cloud[index];
    const bool valid = pcl::isXYZFinite(point) &&
                       (!remove_zero_intensity_ || detail::hasPositiveIntensity(point));
    if (valid != this->negative_)
      indices.push_back(index);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(index);
  }
}

} // namespace pcl_terrain
