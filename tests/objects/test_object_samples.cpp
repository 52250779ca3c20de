// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/objects/object_samples.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using pcl_terrain::ClusteringScores;
using pcl_terrain::ObjectFeatures;
using pcl_terrain::ObjectSampleCollector;
using pcl_terrain::ObjectTruth;
using pcl_terrain_test::clusterOf;
using pcl_terrain_test::errorMessage;

// 14 points: object 1 (a car) at 0–4, object 2 (a stone) at 5–7, object 3 (a bench) at 8–9,
// ground returns above the threshold at 10–13.
ObjectTruth
truth()
{
  const int none = pcl_terrain::no_class;
  ObjectTruth t;
  t.class_names = {"wall", "car", "stone", "bench"};
  t.instance = {1, 1, 1, 1, 1, 2, 2, 2, 3, 3, -1, -1, -1, -1};
  t.object_class = {1, 1, 1, 1, 1, 2, 2, 2, 3, 3, none, none, none, none};
  return t;
}

// Cluster A: four points of the car; B: the stone and one car point; C: ground returns. The
// bench was not clustered (too small), one ground point neither.
const std::vector<pcl::PointIndices> clusters{clusterOf({0, 1, 2, 3}), clusterOf({4, 5, 6, 7}),
                                              clusterOf({10, 11, 12})};
const pcl::Indices candidates{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};

ObjectFeatures
featuresOf(int clusters_count, int columns)
{
  ObjectFeatures features;
  features.values = pcl_terrain::FeatureMatrix::Zero(clusters_count, columns);
  for (int r = 0; r < clusters_count; ++r)
    features.values(r, 0) = static_cast<float>(r + 1);
  features.boxes.resize(static_cast<std::size_t>(clusters_count));
  return features;
}

TEST(ClusteringScores, PurityAndCompletenessByHand)
{
  const ClusteringScores scores = pcl_terrain::scoreClustering(clusters, truth().instance, candidates);
  // Clustered: 4 + 4 + 3 = 11 points; their majority objects hold 4 + 3 + 3.
  EXPECT_EQ(scores.clustered_points, 11);
  EXPECT_EQ(scores.pure_points, 10);
  EXPECT_DOUBLE_EQ(scores.purity(), 10.0 / 11.0);
  // Object points: car 5, stone 3, bench 2; their best clusters hold 4, 3 and 0.
  EXPECT_EQ(scores.object_points, 10);
  EXPECT_EQ(scores.complete_points, 7);
  EXPECT_DOUBLE_EQ(scores.completeness(), 0.7);
}

TEST(ClusteringScores, NoPointsGiveNaNAndCountsAdd)
{
  const ClusteringScores none = pcl_terrain::scoreClustering({}, truth().instance, {});
  EXPECT_TRUE(std::isnan(none.purity()));
  EXPECT_TRUE(std::isnan(none.completeness()));
  ClusteringScores sum = pcl_terrain::scoreClustering(clusters, truth().instance, candidates);
  sum += sum;
  EXPECT_EQ(sum.clustered_points, 22);
  EXPECT_DOUBLE_EQ(sum.completeness(), 0.7);
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>(
                [] { pcl_terrain::scoreClustering({clusterOf({20})}, truth().instance, {}); }),
            "[pcl_terrain::scoreClustering] point 20 has no truth: the truth holds 14 points; expected one entry per "
            "cloud point");
}

TEST(ObjectSampleCollector, OneSamplePerObjectClusterGroupedByTrueObject)
{
  ObjectSampleCollector collector(2);
  const int columns = 12;
  EXPECT_EQ(collector.add("drive_a", clusters, featuresOf(3, columns), truth(), candidates), 2);
  // The same car seen again in a later frame of the same drive, and in another drive.
  EXPECT_EQ(collector.add("drive_a", {clusters[0]}, featuresOf(1, columns), truth(), candidates), 1);
  EXPECT_EQ(collector.add("drive_b", {clusters[0]}, featuresOf(1, columns), truth(), candidates), 1);

  const auto& samples = collector.samples();
  ASSERT_EQ(samples.size(), 4);
  // Labels in the collector's class order: car = 3, stone = 5.
  EXPECT_EQ(samples.labels, (std::vector<int>{3, 5, 3, 3}));
  EXPECT_EQ(samples.groups, (std::vector<int>{0, 1, 0, 2}));
  EXPECT_EQ(samples.group_names, (std::vector<std::string>{"drive_a#1", "drive_a#2", "drive_b#1"}));
  EXPECT_EQ(samples.values.col(0).transpose(), Eigen::RowVector4f(1.0f, 2.0f, 1.0f, 1.0f));
  EXPECT_EQ(samples.schema.feature_set, "object b=2");
  EXPECT_EQ(collector.scores().clustered_points, 11 + 4 + 4);
}

TEST(ObjectSampleCollector, MismatchedInputsAreNamed)
{
  using pcl_terrain::InvalidInput;
  ObjectSampleCollector collector(2);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { collector.add("a", clusters, featuresOf(2, 12), truth(), candidates); }),
            "[pcl_terrain::ObjectSampleCollector::add] a: 2 feature rows for 3 clusters; expected one row per cluster");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { collector.add("a", clusters, featuresOf(3, 24), truth(), candidates); }),
            "[pcl_terrain::ObjectSampleCollector::add] a: 24 feature columns; expected 12 (object b=2)");
  ObjectTruth short_truth = truth();
  short_truth.object_class.pop_back();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { collector.add("a", clusters, featuresOf(3, 12), short_truth, candidates); }),
            "[pcl_terrain::ObjectSampleCollector::add] a: 14 instances but 13 object classes; expected one of each per "
            "point");
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([] { ObjectSampleCollector(2, {}); }),
            "[pcl_terrain::ObjectSampleCollector] class_names is empty; expected at least one class");
}

} // namespace
