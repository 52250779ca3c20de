// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/mapping/elevation_filter.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pcl_terrain {

void
ElevationFilterParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::ElevationFilterParameters";
  check::atLeast(where, prefix + "reset_height", reset_height, 0.0f);
  check::greater(where, prefix + "obstacle_height", obstacle_height, 0.0f);
  check::greater(where, prefix + "min_variance", min_variance, 0.0f);
}

HeightEstimate
updateHeight(const HeightEstimate& estimate, float z, float variance, float reset_height)
{
  if (std::isnan(estimate.height))
    return {z, variance};
  if (std::abs(estimate.height - z) > std::sqrt(estimate.variance) && z >= reset_height) {
    if (z > estimate.height)
      return {z, variance};
    return estimate;
  }
  const float sum = estimate.variance + variance;
  return {(variance * estimate.height + estimate.variance * z) / sum, estimate.variance * variance / sum};
}

ElevationFilter::ElevationFilter(const ElevationFilterParameters& parameters) : parameters_(parameters)
{
  parameters_.validate();
}

void
ElevationFilter::update(TerrainMap& map, const Eigen::Ref<const Eigen::Matrix3Xf>& points, float height_variance, double stamp_s) const
{
  if (!std::isfinite(height_variance) || height_variance < 0.0f)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::ElevationFilter::update] height_variance = " << height_variance
                                        << "; expected a finite value >= 0");
  Eigen::AlignedBox2d bounds;
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    if (points.col(i).allFinite())
      bounds.extend(points.col(i).head<2>().cast<double>());
  if (bounds.isEmpty())
    return;
  map.grow(bounds);

  // z_max per map cell over the window the points cover.
  const TerrainMap::Index lo = map.clampedIndex(bounds.min()), hi = map.clampedIndex(bounds.max());
  const int width = hi.x() - lo.x() + 1, height = hi.y() - lo.y() + 1;
  std::vector<float> z_max(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                           -std::numeric_limits<float>::infinity());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (!points.col(i).allFinite())
      continue;
    const TerrainMap::Index cell = map.clampedIndex(points.col(i).head<2>().cast<double>()) - lo;
    float& top = z_max[static_cast<std::size_t>(cell.y() * width + cell.x())];
    top = std::max(top, points(2, i));
  }
  const float variance = std::max(height_variance, parameters_.min_variance);
  for (int wy = 0; wy < height; ++wy)
    for (int wx = 0; wx < width; ++wx) {
      const float z = z_max[static_cast<std::size_t>(wy * width + wx)];
      if (z == -std::numeric_limits<float>::infinity())
        continue;
      const int cell = map.linearIndex(lo + TerrainMap::Index(wx, wy));
      const HeightEstimate next =
          updateHeight({map.heights()[cell], map.heightVariances()[cell]}, z, variance, parameters_.reset_height);
      map.heights()[cell] = next.height;
      map.heightVariances()[cell] = next.variance;
      map.stamps()[cell] = stamp_s;
    }
}

} // namespace pcl_terrain
