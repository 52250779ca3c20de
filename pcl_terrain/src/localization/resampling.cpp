// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/localization/resampling.h>

#include <cmath>
#include <limits>

namespace pcl_terrain {

void
lowVarianceResample(const std::vector<double>& weights, int count, std::mt19937& rng, std::vector<int>& drawn)
{
  constexpr const char* where = "[pcl_terrain::lowVarianceResample] ";
  if (weights.empty())
    PCL_TERRAIN_THROW(InvalidInput, where << "no weights; expected at least one");
  if (count < 0)
    PCL_TERRAIN_THROW(InvalidInput, where << "count = " << count << "; expected >= 0");
  double total = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
      PCL_TERRAIN_THROW(InvalidInput, where << "weight " << i << " = " << weights[i] << "; expected finite and >= 0");
    total += weights[i];
  }
  if (!(total > 0.0))
    PCL_TERRAIN_THROW(InvalidInput, where << "the weights sum to 0; expected a positive sum");

  drawn.resize(static_cast<std::size_t>(count));
  if (count == 0)
    return;
  const double step = total / count;
  double pointer = std::uniform_real_distribution<double>(0.0, step)(rng);
  double cumulative = weights[0];
  std::size_t i = 0;
  for (int m = 0; m < count; ++m, pointer += step) {
    // The last index closes rounding gaps where the running sum falls short of `pointer`.
    while (pointer > cumulative && i + 1 < weights.size())
      cumulative += weights[++i];
    drawn[static_cast<std::size_t>(m)] = static_cast<int>(i);
  }
}

double
effectiveSampleSize(const std::vector<double>& weights)
{
  double sum = 0.0, squares = 0.0;
  for (const double w : weights) {
    sum += w;
    squares += w * w;
  }
  return squares > 0.0 ? sum * sum / squares : 0.0;
}

int
kldSampleSize(int bins, double epsilon, double z_quantile)
{
  if (bins <= 1)
    return 1;
  const double k = bins - 1;
  const double a = 2.0 / (9.0 * k);
  const double n = k / (2.0 * epsilon) * std::pow(1.0 - a + std::sqrt(a) * z_quantile, 3);
  return n >= std::numeric_limits<int>::max() ? std::numeric_limits<int>::max() : static_cast<int>(std::ceil(n));
}

} // namespace pcl_terrain
