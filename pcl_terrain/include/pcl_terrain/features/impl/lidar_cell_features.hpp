// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/intensity_statistics.h>
#include <pcl_terrain/features/lidar_cell_features.h>

#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace detail {
/** Population standard deviation from sums, clamped against rounding below zero. */
inline float
deviation(double sum, double sum_squares, double n)
{
  const double mean = sum / n;
  return static_cast<float>(std::sqrt(std::max(0.0, sum_squares / n - mean * mean)));
}

} // namespace detail

template <typename PointT>
void
LidarFeatureExtractor<PointT>::compute(LidarCellFeatures& features)
{
  static_assert(pcl::traits::has_intensity_v<PointT>,
                "LidarFeatureExtractor needs a point type with an intensity field");
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::LidarFeatureExtractor::compute] no input cloud set");
  if (grid_ == nullptr)
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::LidarFeatureExtractor::compute] no terrain grid set");
  const auto& cloud = *this->input_;
  const TerrainGrid& grid = *grid_;
  // The grid's point indices address the cloud it was built from; another cloud would give
  // features of the wrong points without any index being out of range.
  if (cloud.size() != grid.sourceCloudSize())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LidarFeatureExtractor::compute] the terrain grid was "
                                    "built from a cloud of "
                                        << grid.sourceCloudSize() << " points, the input cloud has "
                                        << cloud.size() << "; build the grid from this cloud");

  features.cells.clear();
  features.normalized_intensity = normalize_intensity_;
  for (int c = 0; c < grid.size(); ++c)
    if (grid.pointCount(c) > 0)
      features.cells.push_back(c);
  features.values.resize(static_cast<Eigen::Index>(features.cells.size()), lidar_feature_count);

  const Eigen::Vector3f origin = grid.sensorOrigin();
  // The ground normal in the sensor frame, where the points are and the origin is 0.
  const Eigen::Vector3f ground_normal = grid.groundFromSensor().linear().row(2).transpose();
  for (std::size_t row = 0; row < features.cells.size(); ++row) {
    const int cell = features.cells[row];
    const auto indices = grid.pointIndices(cell);
    const auto heights = grid.pointHeights(cell);
    const double n = static_cast<double>(indices.size());

    double h_sum = 0.0, h_squares = 0.0;
    for (const float h : heights) {
      h_sum += h;
      h_squares += static_cast<double>(h) * h;
    }

    intensities_.clear();
    for (const auto index : indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= cloud.size())
        PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LidarFeatureExtractor::compute] grid cell "
                                            << cell << " refers to point " << index
                                            << " of a cloud with " << cloud.size()
                                            << " points; build the grid from this cloud");
      const PointT& point = cloud[index];
      if (!normalize_intensity_) {
        intensities_.push_back(point.intensity);
        continue;
      }
      const Eigen::Vector3f p = point.getVector3fMap();
      const float range = p.norm();
      intensities_.push_back(
          normalizedIntensity(point.intensity, range, range > 0.0f ? std::abs(p.dot(ground_normal)) / range : 1.0f));
    }
    const IntensityStatistics intensity = intensityStatistics(intensities_);

    const Eigen::Vector3f to_origin = origin - grid.cellCentre(cell);
    const float distance = to_origin.norm();

    auto f = features.values.row(static_cast<Eigen::Index>(row));
    f[0] = grid.height(cell);
    f[1] = detail::deviation(h_sum, h_squares, n);
    f[2] = intensity.min;
    f[3] = intensity.max;
    f[4] = intensity.range;
    f[5] = intensity.mean;
    f[6] = intensity.median;
    f[7] = intensity.sigma;
    f[8] = distance;
    f[9] = distance > 0.0f ? std::asin(std::clamp(to_origin.z() / distance, -1.0f, 1.0f)) : 0.0f;
    f[10] = static_cast<float>(n);
  }
  this->deinitCompute();
}

} // namespace pcl_terrain
