// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/features/intensity_statistics.h>
#include <pcl_terrain/objects/object_features.h>

#include <pcl/common/point_tests.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

template <typename PointT>
void
ObjectFeatureExtractor<PointT>::setHistogramBins(int bins)
{
  check::atLeast("pcl_terrain::ObjectFeatureExtractor::setHistogramBins", "histogram_bins", bins, 1);
  bins_ = bins;
}

template <typename PointT>
void
ObjectFeatureExtractor<PointT>::setIntensityRange(float low, float high)
{
  constexpr const char* where = "pcl_terrain::ObjectFeatureExtractor::setIntensityRange";
  if (!std::isfinite(low))
    check::detail::fail(where, "intensity_low", low, "a finite value");
  check::greater(where, "intensity_high", high, low);
  intensity_low_ = low;
  intensity_high_ = high;
}

template <typename PointT>
void
ObjectFeatureExtractor<PointT>::setMinExtent(float extent_m)
{
  check::greater("pcl_terrain::ObjectFeatureExtractor::setMinExtent", "min_extent", extent_m, 0.0f);
  min_extent_ = extent_m;
}

template <typename PointT>
void
ObjectFeatureExtractor<PointT>::compute(const std::vector<pcl::PointIndices>& clusters, ObjectFeatures& objects)
{
  static_assert(pcl::traits::has_intensity_v<PointT>,
                "ObjectFeatureExtractor needs a point type with an intensity field");
  constexpr const char* where = "[pcl_terrain::ObjectFeatureExtractor::compute]";
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter, where << " no input cloud set");
  const auto& cloud = *this->input_;
  objects.boxes.clear();
  objects.values.resize(static_cast<Eigen::Index>(clusters.size()), 10 + bins_);
  const float bin_scale = static_cast<float>(bins_) / (intensity_high_ - intensity_low_);

  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const pcl::Indices& indices = clusters[c].indices;
    if (indices.empty())
      PCL_TERRAIN_THROW(InvalidInput, where << " cluster " << c << " has 0 points; expected at least 1");
    points_ground_.clear();
    intensities_.clear();
    for (const auto index : indices) {
      if (index < 0 || static_cast<std::size_t>(index) >= cloud.size())
        PCL_TERRAIN_THROW(InvalidInput, where << " cluster " << c << " refers to point " << index << " of a cloud with "
                                              << cloud.size() << " points; expected indices into the input cloud");
      const PointT& point = cloud[index];
      if (!pcl::isXYZFinite(point) || !std::isfinite(point.intensity))
        PCL_TERRAIN_THROW(InvalidInput, where << " cluster " << c << " holds point " << index
                                              << ", which is not finite; expected the finite points of a clustering");
      points_ground_.push_back(ground_T_sensor_ * point.getVector3fMap());
      intensities_.push_back(point.intensity);
    }
    const UprightBox box = fitUprightBox(points_ground_);
    auto f = objects.values.row(static_cast<Eigen::Index>(c));
    f.setZero();
    f[0] = box.length_m;
    f[1] = box.width_m;
    f[2] = box.height_m;
    const float volume = std::max(box.length_m, min_extent_) * std::max(box.width_m, min_extent_) *
                         std::max(box.height_m, min_extent_);
    const float n = static_cast<float>(indices.size());
    f[3] = n / volume;
    // Binned before intensityStatistics() reorders the values.
    for (const float intensity : intensities_) {
      const int bin = static_cast<int>(std::floor((intensity - intensity_low_) * bin_scale));
      f[10 + std::clamp(bin, 0, bins_ - 1)] += 1.0f / n;
    }
    const IntensityStatistics statistics = intensityStatistics(intensities_);
    f[4] = statistics.min;
    f[5] = statistics.max;
    f[6] = statistics.range;
    f[7] = statistics.mean;
    f[8] = statistics.median;
    f[9] = statistics.sigma;
    objects.boxes.push_back(box);
  }
  this->deinitCompute();
}

} // namespace pcl_terrain
