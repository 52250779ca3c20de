// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <test_clouds.h>

#include <pcl_terrain/filters/invalid_return_filter.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using pcl_terrain_test::makePoint;

using Cloud = pcl::PointCloud<pcl::PointXYZI>;

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

// One point of each kind; the comment says whether the filter keeps it by default.
Cloud::Ptr
mixedCloud()
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(1.0f, 2.0f, 3.0f, 0.5f));   // 0 kept
  cloud->push_back(makePoint(nan, 2.0f, 3.0f, 0.5f));    // 1 NaN x
  cloud->push_back(makePoint(1.0f, inf, 3.0f, 0.5f));    // 2 +Inf y
  cloud->push_back(makePoint(1.0f, 2.0f, -inf, 0.5f));   // 3 -Inf z
  cloud->push_back(makePoint(1.0f, 2.0f, 3.0f, 0.0f));   // 4 intensity 0: the FX6's "no return"
  cloud->push_back(makePoint(1.0f, 2.0f, 3.0f, -0.0f));  // 5 negative zero
  cloud->push_back(makePoint(1.0f, 2.0f, 3.0f, -1.0f));  // 6 negative intensity
  cloud->push_back(makePoint(1.0f, 2.0f, 3.0f, nan));    // 7 NaN intensity
  cloud->push_back(makePoint(-4.0f, 0.0f, 0.0f, 1e-6f)); // 8 kept: tiny but positive
  cloud->push_back(makePoint(0.0f, 0.0f, 0.0f, 1.0f));   // 9 kept: the origin is a finite point
  cloud->is_dense = false;
  return cloud;
}

pcl::Indices
filterIndices(pcl_terrain::InvalidReturnFilter<pcl::PointXYZI>& filter)
{
  pcl::Indices indices;
  filter.filter(indices);
  return indices;
}

TEST(InvalidReturnFilter, RemovesNonFiniteCoordinatesAndNonPositiveIntensity)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter;
  EXPECT_TRUE(filter.getRemoveZeroIntensity());
  filter.setInputCloud(mixedCloud());
  EXPECT_EQ(filterIndices(filter), (pcl::Indices{0, 8, 9}));

  Cloud output;
  filter.filter(output);
  ASSERT_EQ(output.size(), 3u);
  for (const auto& p : output)
    EXPECT_TRUE(pcl::isXYZFinite(p));
  EXPECT_EQ(output[1].getVector3fMap(), Eigen::Vector3f(-4.0f, 0.0f, 0.0f));
}

TEST(InvalidReturnFilter, KeepsZeroIntensityWhenSwitchedOff)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter;
  filter.setRemoveZeroIntensity(false);
  EXPECT_FALSE(filter.getRemoveZeroIntensity());
  filter.setInputCloud(mixedCloud());
  // Only the non-finite coordinates go; every intensity, even NaN, is accepted.
  EXPECT_EQ(filterIndices(filter), (pcl::Indices{0, 4, 5, 6, 7, 8, 9}));
}

TEST(InvalidReturnFilter, ReportsRemovedIndicesAndHonoursNegative)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter(true);
  filter.setInputCloud(mixedCloud());
  EXPECT_EQ(filterIndices(filter), (pcl::Indices{0, 8, 9}));
  EXPECT_EQ(*filter.getRemovedIndices(), (pcl::Indices{1, 2, 3, 4, 5, 6, 7}));
  filter.setNegative(true);
  EXPECT_EQ(filterIndices(filter), (pcl::Indices{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(*filter.getRemovedIndices(), (pcl::Indices{0, 8, 9}));
}

TEST(InvalidReturnFilter, HonoursIndices)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter(true);
  filter.setInputCloud(mixedCloud());
  filter.setIndices(pcl::make_shared<pcl::Indices>(pcl::Indices{9, 4, 1, 0}));
  EXPECT_EQ(filterIndices(filter), (pcl::Indices{9, 0}));
  EXPECT_EQ(*filter.getRemovedIndices(), (pcl::Indices{4, 1}));
}

TEST(InvalidReturnFilter, KeepOrganizedSetsRemovedPointsToNaNInPlace)
{
  Cloud::Ptr cloud = mixedCloud();
  cloud->width = 5;
  cloud->height = 2;
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(cloud);
  filter.setKeepOrganized(true);
  Cloud output;
  filter.filter(output);
  EXPECT_EQ(output.width, 5u);
  EXPECT_EQ(output.height, 2u);
  EXPECT_FALSE(output.is_dense);
  for (std::size_t i = 0; i < output.size(); ++i) {
    const bool kept = i == 0 || i == 8 || i == 9;
    EXPECT_EQ(pcl::isXYZFinite(output[i]), kept) << "point " << i;
    if (kept) {
      EXPECT_EQ(output[i].getVector3fMap(), (*cloud)[i].getVector3fMap());
    }
  }
}

TEST(InvalidReturnFilter, PointXYZRemovesOnlyNonFiniteCoordinates)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->push_back({1.0f, 2.0f, 3.0f});
  cloud->push_back({nan, 0.0f, 0.0f});
  cloud->push_back({0.0f, 0.0f, 0.0f}); // no intensity field: nothing else to test
  cloud->push_back({0.0f, -inf, 0.0f});
  cloud->is_dense = false;
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZ> filter(true);
  filter.setInputCloud(cloud);
  pcl::Indices kept;
  filter.filter(kept);
  EXPECT_EQ(kept, (pcl::Indices{0, 2}));
  EXPECT_EQ(*filter.getRemovedIndices(), (pcl::Indices{1, 3}));
}

TEST(InvalidReturnFilter, MatchesBruteForceOnRandomCloud)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(5000, 5.0f, rng);
  pcl_terrain_test::corruptPoints(*cloud, 0.2f, rng);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (auto& p : *cloud)
    if (unit(rng) < 0.1f)
      p.intensity = 0.0f;
  pcl::Indices expected;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.intensity > 0.0f)
      expected.push_back(static_cast<pcl::index_t>(i));
  }
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(cloud);
  EXPECT_EQ(filterIndices(filter), expected);
  EXPECT_LT(expected.size(), cloud->size() * 8 / 10);
}

TEST(InvalidReturnFilter, EmptyAndAllInvalidCloudsGiveEmptyOutput)
{
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(pcl::make_shared<Cloud>());
  EXPECT_TRUE(filterIndices(filter).empty());

  auto zeros = pcl::make_shared<Cloud>();
  for (int i = 0; i < 20; ++i)
    zeros->push_back(makePoint(static_cast<float>(i), 0.0f, 0.0f, 0.0f));
  filter.setInputCloud(zeros);
  Cloud output;
  filter.filter(output);
  EXPECT_TRUE(output.empty());
}

} // namespace
