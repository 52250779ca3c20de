// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/localization/resampling.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using pcl_terrain::effectiveSampleSize;
using pcl_terrain::InvalidInput;
using pcl_terrain::kldSampleSize;
using pcl_terrain::lowVarianceResample;
using pcl_terrain_test::errorMessage;

std::vector<int>
counts(const std::vector<int>& drawn, std::size_t n)
{
  std::vector<int> c(n, 0);
  for (const int i : drawn)
    ++c[static_cast<std::size_t>(i)];
  return c;
}

TEST(LowVarianceResample, KeepsTheCountAndDrawsInProportion)
{
  // Weights 1…10 (unnormalized), 5000 draws: index i is expected 5000 i / 55 times.
  std::vector<double> weights(10);
  for (int i = 0; i < 10; ++i)
    weights[static_cast<std::size_t>(i)] = i + 1.0;
  std::mt19937 rng{42};
  std::vector<int> drawn;
  lowVarianceResample(weights, 5000, rng, drawn);
  ASSERT_EQ(drawn.size(), 5000u);
  EXPECT_TRUE(std::is_sorted(drawn.begin(), drawn.end()));
  const std::vector<int> c = counts(drawn, weights.size());
  double chi2 = 0.0;
  for (int i = 0; i < 10; ++i) {
    const double expected = 5000.0 * (i + 1.0) / 55.0;
    // Systematic resampling: ⌊expected⌋ or ⌈expected⌉, never further off.
    EXPECT_LE(std::abs(c[static_cast<std::size_t>(i)] - expected), 1.0) << i;
    chi2 += (c[static_cast<std::size_t>(i)] - expected) * (c[static_cast<std::size_t>(i)] - expected) / expected;
  }
  EXPECT_LT(chi2, 21.67); // χ²_0.99 with 9 degrees of freedom
}

TEST(LowVarianceResample, ChiSquareOverSeedsWithFewDraws)
{
  // 4 draws from weights (0.1, 0.2, 0.3, 0.4), pooled over 20 000 seeded runs: the pooled counts
  // must pass χ² against 80 000 · w (χ²_0.99, 3 dof = 11.34), though each run rounds hard.
  const std::vector<double> weights{0.1, 0.2, 0.3, 0.4};
  std::mt19937 rng{123};
  std::vector<int> pooled(4, 0), drawn;
  for (int run = 0; run < 20000; ++run) {
    lowVarianceResample(weights, 4, rng, drawn);
    ASSERT_EQ(drawn.size(), 4u);
    for (const int i : drawn)
      ++pooled[static_cast<std::size_t>(i)];
  }
  double chi2 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double expected = 80000.0 * weights[i];
    chi2 += (pooled[i] - expected) * (pooled[i] - expected) / expected;
  }
  EXPECT_LT(chi2, 11.34);
}

TEST(LowVarianceResample, ZeroWeightsAreNeverDrawn)
{
  const std::vector<double> weights{0.0, 1.0, 0.0, 0.0, 3.0, 0.0};
  std::mt19937 rng{5};
  std::vector<int> drawn;
  lowVarianceResample(weights, 8, rng, drawn);
  EXPECT_EQ(counts(drawn, weights.size()), (std::vector<int>{0, 2, 0, 0, 6, 0}));
}

TEST(LowVarianceResample, BadWeightsAreRefused)
{
  std::mt19937 rng{5};
  std::vector<int> drawn;
  EXPECT_EQ(errorMessage<InvalidInput>([&] { lowVarianceResample({}, 3, rng, drawn); }),
            "[pcl_terrain::lowVarianceResample] no weights; expected at least one");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { lowVarianceResample({0.5, -0.1}, 3, rng, drawn); }),
            "[pcl_terrain::lowVarianceResample] weight 1 = -0.1; expected finite and >= 0");
  EXPECT_EQ(errorMessage<InvalidInput>(
                [&] { lowVarianceResample({0.5, std::numeric_limits<double>::quiet_NaN()}, 3, rng, drawn); }),
            "[pcl_terrain::lowVarianceResample] weight 1 = nan; expected finite and >= 0");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { lowVarianceResample({0.0, 0.0}, 3, rng, drawn); }),
            "[pcl_terrain::lowVarianceResample] the weights sum to 0; expected a positive sum");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { lowVarianceResample({1.0}, -1, rng, drawn); }),
            "[pcl_terrain::lowVarianceResample] count = -1; expected >= 0");
}

TEST(EffectiveSampleSize, EqualAndDegenerateWeights)
{
  EXPECT_DOUBLE_EQ(effectiveSampleSize(std::vector<double>(8, 0.125)), 8.0);
  EXPECT_DOUBLE_EQ(effectiveSampleSize({0.0, 1.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(effectiveSampleSize({1.0, 3.0}), 16.0 / 10.0);
  EXPECT_DOUBLE_EQ(effectiveSampleSize({0.0, 0.0}), 0.0);
}

TEST(KldSampleSize, FoxBoundByHand)
{
  // k = 11, ε = 0.05, z = 2.326: 10/0.1 · (1 − 2/90 + √(2/90) · 2.326)³ = 100 · 1.32454…³.
  const double a = 2.0 / 90.0;
  EXPECT_EQ(kldSampleSize(11, 0.05, 2.326), static_cast<int>(std::ceil(100.0 * std::pow(1.0 - a + std::sqrt(a) * 2.326, 3))));
  EXPECT_EQ(kldSampleSize(11, 0.05, 2.326), 233);
  EXPECT_EQ(kldSampleSize(1, 0.05, 2.326), 1);
  EXPECT_GT(kldSampleSize(100, 0.01, 2.326), kldSampleSize(100, 0.05, 2.326));
}

} // namespace
