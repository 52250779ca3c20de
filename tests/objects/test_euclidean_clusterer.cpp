// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <kitti_scan.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/objects/above_ground_filter.h>
#include <pcl_terrain/objects/euclidean_clusterer.h>
#include <pcl_terrain/segmentation/ground_plane.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using pcl_terrain::EuclideanClusterer;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

using Clusters = std::vector<pcl::Indices>;

// The oracle: stock PCL with a k-d tree (PCL's own default for unorganized clouds; for organized
// ones it would pick the approximate OrganizedNeighbor), in our deterministic order.
Clusters
pclClusters(const Cloud::ConstPtr& cloud, const pcl::IndicesPtr& indices, double r, int min_size,
            int max_size = std::numeric_limits<int>::max())
{
  pcl::EuclideanClusterExtraction<pcl::PointXYZI> extraction;
  extraction.setInputCloud(cloud);
  if (indices)
    extraction.setIndices(indices);
  extraction.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZI>>(false));
  extraction.setClusterTolerance(r);
  extraction.setMinClusterSize(min_size);
  extraction.setMaxClusterSize(max_size);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  Clusters clusters;
  for (const auto& cluster : found)
    clusters.push_back(cluster.indices);
  std::sort(clusters.begin(), clusters.end(), [](const pcl::Indices& a, const pcl::Indices& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

Clusters
ourClusters(const Cloud::ConstPtr& cloud, const pcl::IndicesPtr& indices, double r, int min_size,
            int max_size = std::numeric_limits<int>::max(), int window = 2)
{
  EuclideanClusterer<pcl::PointXYZI> clusterer;
  clusterer.setInputCloud(cloud);
  if (indices)
    clusterer.setIndices(indices);
  clusterer.setClusterTolerance(r);
  clusterer.setMinClusterSize(min_size);
  clusterer.setMaxClusterSize(max_size);
  clusterer.setWindowHalfSize(window);
  std::vector<pcl::PointIndices> found;
  clusterer.extract(found);
  Clusters clusters;
  for (const auto& cluster : found) {
    EXPECT_EQ(cluster.header.frame_id, cloud->header.frame_id);
    clusters.push_back(cluster.indices);
  }
  return clusters;
}

// Random clouds of dense blobs and sparse points, r around the blob spacing so that clusters
// merge, split and drop out of the size bounds.
TEST(EuclideanClusterer, ClustersEqualPclOnRandomClouds)
{
  std::mt19937 rng{42};
  std::size_t clusters_seen = 0;
  for (const float extent : {2.0f, 5.0f, 10.0f}) {
    auto cloud = pcl_terrain_test::randomClusteredCloud(3000, extent, rng);
    cloud->header.frame_id = "laser3d";
    for (const double r : {0.05, 0.2, 0.4})
      for (const int min_size : {1, 5, 50}) {
        const Clusters expected = pclClusters(cloud, nullptr, r, min_size, 800);
        clusters_seen += expected.size();
        EXPECT_EQ(ourClusters(cloud, nullptr, r, min_size, 800), expected)
            << "extent " << extent << ", r " << r << ", min " << min_size;
      }
  }
  EXPECT_GT(clusters_seen, 1000u);
}

// The FX6's organized 29 × 59 frames of scenes with random boxes, clustered above the ground as
// the pipeline does: the window pass and the exact pass together give PCL's clusters, whatever
// the window size, and the same as the unorganized copy.
TEST(EuclideanClusterer, ClustersEqualPclOnOrganizedFx6Frames)
{
  std::mt19937 rng{7};
  std::uniform_real_distribution<float> x(1.0f, 6.0f), y(-3.0f, 3.0f), size(0.1f, 1.2f), top(0.3f, 1.5f);
  int clusters_seen = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    auto scene = pcl_terrain::simulation::SyntheticScene::campusPatch();
    for (int b = 0; b < 6; ++b) {
      const Eigen::Vector3f corner(x(rng), y(rng), 0.0f);
      scene.boxes.push_back({corner, corner + Eigen::Vector3f(size(rng), size(rng), top(rng))});
    }
    pcl_terrain::simulation::AngularScanOptions options;
    options.seed = seed;
    const auto frame = pcl_terrain::simulation::scanScene(scene, options);
    const auto cloud = pcl::make_shared<Cloud>(frame.cloud);
    ASSERT_TRUE(cloud->isOrganized());

    pcl_terrain::AboveGroundFilter<pcl::PointXYZI> above;
    above.setInputCloud(cloud);
    above.setGroundTransform(frame.ground_T_sensor);
    auto indices = pcl::make_shared<pcl::Indices>();
    above.filter(*indices);
    ASSERT_GT(indices->size(), 50u);

    const Clusters expected = pclClusters(cloud, indices, 0.2, 3);
    clusters_seen += static_cast<int>(expected.size());
    for (const int window : {0, 1, 2, 4})
      EXPECT_EQ(ourClusters(cloud, indices, 0.2, 3, std::numeric_limits<int>::max(), window), expected)
          << "seed " << seed << ", window " << window;
    EXPECT_EQ(ourClusters(pcl_terrain_test::unorganizedCopy(*cloud), indices, 0.2, 3), expected) << "seed " << seed;
  }
  EXPECT_GT(clusters_seen, 12);
}

// Pairs of points whose float distance lies a few ulps around r, each pair far from the others:
// PCL joins those with d² < float(r²) and so must we, at exactly r included.
TEST(EuclideanClusterer, PointsAtExactlyTheRadiusAreSplitAsPclSplitsThem)
{
  auto cloud = pcl::make_shared<Cloud>();
  const float r = 0.2f;
  float offset = r;
  for (int k = 0; k < 8; ++k)
    offset = std::nextafter(offset, 0.0f);
  for (int pair = 0; pair < 17; ++pair, offset = std::nextafter(offset, 1.0f)) {
    const float base = 10.0f * static_cast<float>(pair);
    cloud->push_back(makePoint(base, 1.0f, 0.5f));
    cloud->push_back(makePoint(base + offset, 1.0f, 0.5f));
  }
  // Also along a diagonal, where the rounding of the sum matters.
  cloud->push_back(makePoint(500.0f, 0.0f, 0.0f));
  cloud->push_back(makePoint(500.0f + r * 0.6f, r * 0.8f, 0.0f));
  const Clusters expected = pclClusters(cloud, nullptr, r, 1);
  int joined = 0;
  for (const auto& cluster : expected)
    joined += cluster.size() == 2 ? 1 : 0;
  ASSERT_GT(joined, 0);
  ASSERT_LT(joined, 18);
  EXPECT_EQ(ourClusters(cloud, nullptr, r, 1), expected);
}

TEST(EuclideanClusterer, SinglePointsAreClustersOfOneWhenTheMinimumAllows)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(0.0f, 0.0f, 1.0f));
  cloud->push_back(makePoint(5.0f, 0.0f, 1.0f));
  cloud->push_back(makePoint(5.1f, 0.0f, 1.0f));
  EXPECT_EQ(ourClusters(cloud, nullptr, 0.2, 1), (Clusters{{1, 2}, {0}}));
  EXPECT_EQ(ourClusters(cloud, nullptr, 0.2, 2), (Clusters{{1, 2}}));
  EXPECT_EQ(ourClusters(cloud, nullptr, 0.2, 1, 1), (Clusters{{0}}));
}

TEST(EuclideanClusterer, EqualSizesAreOrderedByTheirFirstIndex)
{
  auto cloud = pcl::make_shared<Cloud>();
  for (const float x : {9.0f, 0.0f, 5.0f, 9.1f, 0.1f, 5.1f})
    cloud->push_back(makePoint(x, 0.0f, 1.0f));
  EXPECT_EQ(ourClusters(cloud, nullptr, 0.2, 1), (Clusters{{0, 3}, {1, 4}, {2, 5}}));
}

TEST(EuclideanClusterer, EmptyAndNonFiniteInputGivesNoClusters)
{
  EXPECT_TRUE(ourClusters(pcl::make_shared<Cloud>(), nullptr, 0.2, 1).empty());
  auto cloud = pcl::make_shared<Cloud>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud->push_back(makePoint(nan, nan, nan));
  cloud->push_back(makePoint(1.0f, std::numeric_limits<float>::infinity(), 0.0f));
  cloud->is_dense = false;
  EXPECT_TRUE(ourClusters(cloud, nullptr, 0.2, 1).empty());
  // A non-finite point between two finite ones neither joins nor splits them.
  cloud->push_back(makePoint(1.0f, 0.0f, 0.0f));
  cloud->push_back(makePoint(1.1f, 0.0f, 0.0f));
  EXPECT_EQ(ourClusters(cloud, nullptr, 0.2, 1), (Clusters{{2, 3}}));
}

TEST(EuclideanClusterer, DuplicateIndicesCountOnce)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(0.0f, 0.0f, 1.0f));
  cloud->push_back(makePoint(0.1f, 0.0f, 1.0f));
  auto indices = pcl::make_shared<pcl::Indices>(pcl::Indices{1, 0, 1, 0});
  EXPECT_EQ(ourClusters(cloud, indices, 0.2, 1), (Clusters{{0, 1}}));
}

TEST(EuclideanClusterer, ClustersEqualPclOnAKittiScan)
{
  const auto cloud = pcl_terrain_test::readKittiScan(pcl_terrain_test::kittiScanPath(), 4);
  if (!cloud)
    GTEST_SKIP() << pcl_terrain_test::missingDataMessage(pcl_terrain_test::kittiScanPath());
  pcl_terrain::AboveGroundFilter<pcl::PointXYZI> above;
  above.setInputCloud(cloud);
  // The HDL-64E is 1.73 m above the (level) road.
  above.setGroundTransform(pcl_terrain::GroundPlane::fromMounting(1.73f, 0.0f, 0.0f).groundFromSensor());
  auto indices = pcl::make_shared<pcl::Indices>();
  above.filter(*indices);
  const Clusters expected = pclClusters(cloud, indices, 0.2, 5);
  ASSERT_GT(expected.size(), 20u);
  EXPECT_EQ(ourClusters(cloud, indices, 0.2, 5), expected);
}

TEST(EuclideanClusterer, InvalidParametersAreNamed)
{
  using pcl_terrain::InvalidParameter;
  EuclideanClusterer<pcl::PointXYZI> clusterer;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.setClusterTolerance(-0.2); }),
            "[pcl_terrain::EuclideanClusterer::setClusterTolerance] cluster_tolerance = -0.2; expected > 0");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.setMinClusterSize(0); }),
            "[pcl_terrain::EuclideanClusterer::setMinClusterSize] min_cluster_size = 0; expected >= 1");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.setMaxClusterSize(-3); }),
            "[pcl_terrain::EuclideanClusterer::setMaxClusterSize] max_cluster_size = -3; expected >= 1");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.setWindowHalfSize(-1); }),
            "[pcl_terrain::EuclideanClusterer::setWindowHalfSize] window_half_size = -1; expected >= 0");
  std::vector<pcl::PointIndices> clusters;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.extract(clusters); }),
            "[pcl_terrain::EuclideanClusterer::extract] no input cloud set");
  clusterer.setInputCloud(pcl::make_shared<Cloud>());
  clusterer.setMinClusterSize(10);
  clusterer.setMaxClusterSize(4);
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { clusterer.extract(clusters); }),
            "[pcl_terrain::EuclideanClusterer::extract] min_cluster_size = 10 > max_cluster_size = 4; "
            "expected min_cluster_size <= max_cluster_size");
  EXPECT_DOUBLE_EQ(clusterer.getClusterTolerance(), 0.2);
}

TEST(AboveGroundFilter, KeepsFinitePointsHigherThanTheMinimumInTheGroundFrame)
{
  auto cloud = pcl::make_shared<Cloud>();
  // Sensor 0.5 m above level ground: ground-frame height = sensor z + 0.5.
  cloud->push_back(makePoint(2.0f, 0.0f, -0.5f));  // on the ground
  cloud->push_back(makePoint(2.0f, 0.0f, -0.35f)); // exactly 0.15 m: not above
  cloud->push_back(makePoint(2.0f, 0.0f, -0.3f));  // 0.2 m
  cloud->push_back(makePoint(std::numeric_limits<float>::quiet_NaN(), 0.0f, 1.0f));
  cloud->push_back(makePoint(3.0f, 1.0f, 0.5f)); // 1 m
  pcl_terrain::AboveGroundFilter<pcl::PointXYZI> above(true);
  above.setInputCloud(cloud);
  above.setGroundTransform(pcl_terrain::GroundPlane::fromMounting(0.5f, 0.0f, 0.0f).groundFromSensor());
  pcl::Indices kept;
  above.filter(kept);
  EXPECT_EQ(kept, (pcl::Indices{2, 4}));
  EXPECT_EQ(*above.getRemovedIndices(), (pcl::Indices{0, 1, 3}));
  above.setMinHeight(0.9f);
  above.filter(kept);
  EXPECT_EQ(kept, (pcl::Indices{4}));
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([&] { above.setMinHeight(std::nanf("")); }),
            "[pcl_terrain::AboveGroundFilter::setMinHeight] min_height = nan; expected a finite value");
}

} // namespace
