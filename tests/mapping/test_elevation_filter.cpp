// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/mapping/elevation_filter.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using pcl_terrain::ElevationFilter;
using pcl_terrain::ElevationFilterParameters;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

constexpr float variance = 1e-4f; // σ_z = 1 cm

TerrainMap
oneCellMap()
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  return TerrainMap(parameters, TerrainMap::Position(0.1, 0.1)); // the cell [0, 0.2)²
}

/** Points in the cell (0.1, 0.1) at the given heights. */
Eigen::Matrix3Xf
pointsAt(const std::vector<float>& heights)
{
  Eigen::Matrix3Xf points(3, static_cast<Eigen::Index>(heights.size()));
  for (std::size_t i = 0; i < heights.size(); ++i)
    points.col(static_cast<Eigen::Index>(i)) << 0.05f + 0.01f * static_cast<float>(i), 0.1f, heights[i];
  return points;
}

/** Feeds one z_max per frame and returns (h, σ_h²) after each. */
std::vector<std::pair<float, float>>
script(const std::vector<float>& z_max)
{
  TerrainMap map = oneCellMap();
  const ElevationFilter filter;
  std::vector<std::pair<float, float>> estimates;
  for (std::size_t t = 0; t < z_max.size(); ++t) {
    filter.update(map, pointsAt({z_max[t]}), variance, static_cast<double>(t));
    estimates.emplace_back(map.heights()[0], map.heightVariances()[0]);
  }
  return estimates;
}

TEST(UpdateHeight, KalmanWithinOneSigma)
{
  // h = 0.10 ± 0.01, z = 0.105: both weigh 1/2, the variance halves.
  const auto next = pcl_terrain::updateHeight({0.10f, variance}, 0.105f, variance, 0.05f);
  EXPECT_NEAR(next.height, 0.1025f, 1e-7f);
  EXPECT_NEAR(next.variance, variance / 2.0f, 1e-10f);
  const auto first = pcl_terrain::updateHeight({NAN, NAN}, 0.3f, variance, 0.05f);
  EXPECT_EQ(first.height, 0.3f);
  EXPECT_EQ(first.variance, variance);
}

TEST(ElevationFilter, NearGroundHeightsAreAveragedByTheResetRule)
{
  // 0.01 then 0.03: 2 cm > σ_h = 1 cm, but z < reset_height = 5 cm, so Kalman: 0.02, σ² / 2.
  const auto estimates = script({0.01f, 0.03f});
  EXPECT_NEAR(estimates[1].first, 0.02f, 1e-7f);
  EXPECT_NEAR(estimates[1].second, variance / 2.0f, 1e-10f);
}

TEST(ElevationFilter, ApproachedWallRaisesTheHeightByLeapsAndKeepsIt)
{
  // The tilted scanner sees the foot of the wall, then ever higher parts, then the foot again.
  const auto estimates = script({0.02f, 0.5f, 1.2f, 0.3f});
  EXPECT_NEAR(estimates[0].first, 0.02f, 1e-7f);
  EXPECT_NEAR(estimates[1].first, 0.5f, 1e-7f);
  EXPECT_NEAR(estimates[2].first, 1.2f, 1e-7f);
  EXPECT_NEAR(estimates[2].second, variance, 1e-10f);
  EXPECT_NEAR(estimates[3].first, 1.2f, 1e-7f); // max(h, z): no shrinking by leaps
  EXPECT_NEAR(estimates[3].second, variance, 1e-10f);
}

TEST(ElevationFilter, ObstacleThatLeavesIsForgottenAfterSixFrames)
{
  // h = 1 m, then the ground (z = 0 < reset_height) six times: Kalman gains 1/2, 1/3, … give
  // h = 1/(n + 1) and σ_h² = σ_z² / (n + 1); τ = 0.15 is passed at 1/7.
  TerrainMap map = oneCellMap();
  const ElevationFilter filter;
  filter.update(map, pointsAt({1.0f}), variance, 0.0);
  EXPECT_TRUE(filter.isObstacle(map, 0));
  for (int n = 1; n <= 6; ++n) {
    filter.update(map, pointsAt({0.0f}), variance, n);
    EXPECT_NEAR(map.heights()[0], 1.0f / static_cast<float>(n + 1), 1e-6f) << n;
    EXPECT_NEAR(map.heightVariances()[0], variance / static_cast<float>(n + 1), 1e-9f) << n;
    EXPECT_EQ(filter.isObstacle(map, 0), n < 6) << n;
  }
  EXPECT_EQ(map.stamps()[0], 6.0);
}

TEST(ElevationFilter, ObservationIsTheHighestPointOfTheCell)
{
  TerrainMap map = oneCellMap();
  const ElevationFilter filter;
  Eigen::Matrix3Xf points = pointsAt({0.1f, 0.3f, 0.2f, 0.0f});
  points.col(3) << NAN, 0.1f, 5.0f; // no return: skipped
  filter.update(map, points, 0.0f, 0.0); // σ_z² = 0 is raised to min_variance
  EXPECT_EQ(map.heights()[0], 0.3f);
  EXPECT_EQ(map.heightVariances()[0], 1e-4f);
  EXPECT_EQ(map.observations()[0], 0u);
}

TEST(ElevationFilter, PointsOutsideTheMapGrowIt)
{
  TerrainMap map = oneCellMap();
  Eigen::Matrix3Xf points(3, 2);
  points << 0.1f, 3.05f, 0.1f, -2.05f, 0.4f, 0.6f;
  ElevationFilter().update(map, points, variance, 0.0);
  TerrainMap::Index far;
  ASSERT_TRUE(map.index(TerrainMap::Position(3.05, -2.05), far));
  EXPECT_EQ(map.heights()[map.linearIndex(far)], 0.6f);
  int with_height = 0;
  for (int c = 0; c < map.cellCount(); ++c)
    with_height += std::isnan(map.heights()[c]) ? 0 : 1;
  EXPECT_EQ(with_height, 2);
}

TEST(ElevationFilter, BadInputsThrow)
{
  TerrainMap map = oneCellMap();
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { ElevationFilter().update(map, pointsAt({0.1f}), -1.0f, 0.0); })
                .find("height_variance = -1; expected a finite value >= 0"),
            std::string::npos);
  ElevationFilterParameters parameters;
  parameters.obstacle_height = 0.0f;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { ElevationFilter{parameters}; }).find("obstacle_height = 0; expected > 0"),
            std::string::npos);
  parameters = {};
  parameters.min_variance = -1.0f;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { ElevationFilter{parameters}; }).find("min_variance = -1; expected > 0"),
            std::string::npos);
}

} // namespace
