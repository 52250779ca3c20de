// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/features/intensity_statistics.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

IntensityStatistics
intensityStatistics(std::vector<float>& values)
{
  IntensityStatistics statistics;
  double sum = 0.0, squares = 0.0;
  for (const float value : values) {
    sum += value;
    squares += static_cast<double>(value) * value;
  }
  const auto [lowest, highest] = std::minmax_element(values.begin(), values.end());
  statistics.min = *lowest;
  statistics.max = *highest;
  statistics.range = statistics.max - statistics.min;
  const double n = static_cast<double>(values.size());
  const double mean = sum / n;
  statistics.mean = static_cast<float>(mean);
  // Clamped against rounding below zero.
  statistics.sigma = static_cast<float>(std::sqrt(std::max(0.0, squares / n - mean * mean)));

  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  statistics.median = *middle;
  if (values.size() % 2 == 0)
    statistics.median = 0.5f * (*std::max_element(values.begin(), middle) + *middle);
  return statistics;
}

} // namespace pcl_terrain
