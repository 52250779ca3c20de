// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/voxel_hash.h>
#include <pcl_terrain/filters/radius_outlier_filter.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace pcl_terrain {

template <typename PointT>
void
RadiusOutlierFilter<PointT>::setRadiusSearch(double radius)
{
  check::greater("pcl_terrain::RadiusOutlierFilter::setRadiusSearch", "radius", radius, 0.0);
  radius_ = radius;
}

template <typename PointT>
void
RadiusOutlierFilter<PointT>::setMinNeighborsInRadius(int min_neighbors)
{
  check::atLeast("pcl_terrain::RadiusOutlierFilter::setMinNeighborsInRadius", "min_neighbors",
                 min_neighbors, 0);
  min_neighbors_ = min_neighbors;
}

template <typename PointT>
void
RadiusOutlierFilter<PointT>::setWindowHalfSize(int half_size)
{
  check::atLeast("pcl_terrain::RadiusOutlierFilter::setWindowHalfSize", "window_half_size",
                 half_size, 1);
  window_half_size_ = half_size;
}

template <typename PointT>
void
RadiusOutlierFilter<PointT>::applyFilter(pcl::Indices& indices)
{
  const auto& cloud = *this->input_;
  const float radius_squared = pclSquaredRadiusLimit(radius_, cloud.is_dense);
  const bool organized = cloud.isOrganized();
  const int width = static_cast<int>(cloud.width);
  const int height = static_cast<int>(cloud.height);

  // Built only when a point needs the exhaustive check (or the cloud is unorganized).
  std::optional<VoxelHash> voxel_hash;
  const auto exhaustiveCount = [&](int index) {
    if (!voxel_hash) {
      std::vector<Eigen::Vector3f> positions;
      std::vector<int> ids;
      positions.reserve(cloud.size());
      ids.reserve(cloud.size());
      for (int i = 0; i < static_cast<int>(cloud.size()); ++i)
        if (pcl::isXYZFinite(cloud[i])) {
          positions.push_back(cloud[i].getVector3fMap());
          ids.push_back(i);
        }
      voxel_hash.emplace(positions, ids, static_cast<float>(radius_));
    }
    return voxel_hash->countWithinSquared(cloud[index].getVector3fMap(), index, min_neighbors_,
                                          radius_squared);
  };
  // The image window ring by ring around the pixel: the nearest pixels are the likeliest
  // neighbours, so most points are confirmed after the first ring. Away from the image border
  // the window is a list of index offsets, without bounds checks.
  std::vector<std::pair<int, int>> window; // (row, column) offsets
  std::vector<int> window_offsets;         // the same as offsets of the linear index
  if (organized)
    for (int ring = 1; ring <= window_half_size_; ++ring)
      for (int dr = -ring; dr <= ring; ++dr)
        for (int dc = -ring; dc <= ring; ++dc)
          if (std::max(std::abs(dr), std::abs(dc)) == ring) {
            window.emplace_back(dr, dc);
            window_offsets.push_back(dr * width + dc);
          }
  const int w = window_half_size_;
  const auto windowCount = [&](int index) {
    const int row = index / width;
    const int col = index % width;
    const Eigen::Vector3f query = cloud[index].getVector3fMap();
    // A NaN coordinate makes the comparison false, so invalid pixels never count.
    const auto within = [&](int neighbour) {
      return (cloud[neighbour].getVector3fMap() - query).squaredNorm() <= radius_squared;
    };
    int count = 0;
    if (row >= w && row < height - w && col >= w && col < width - w) {
      for (const int offset : window_offsets)
        if (within(index + offset) && ++count >= min_neighbors_)
          return count;
      return count;
    }
    for (const auto& [dr, dc] : window) {
      const int r = row + dr;
      const int c = col + dc;
      if (r >= 0 && r < height && c >= 0 && c < width && within(r * width + c) && ++count >= min_neighbors_)
        return count;
    }
    return count;
  };

  indices.clear();
  indices.reserve(this->indices_->size());
  this->removed_indices_->clear();
  for (const auto index : *this->indices_) {
    bool inlier = false;
    if (pcl::isXYZFinite(cloud[index])) {
      inlier = min_neighbors_ == 0 || (organized && windowCount(index) >= min_neighbors_) ||
               exhaustiveCount(index) >= min_neighbors_;
    }
    if (inlier != this->negative_)
      indices.push_back(index);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(index);
  }
}

} // namespace pcl_terrain
