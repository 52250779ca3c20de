// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/objects/object_features.h>
#include <pcl_terrain/segmentation/ground_plane.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using pcl_terrain::ObjectFeatureExtractor;
using pcl_terrain::ObjectFeatures;
using pcl_terrain_test::clusterOf;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

// A cross of five points in the ground frame: principal axes x and y, so every feature is
// computed by hand.
Cloud::Ptr
fivePointCross()
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(-1.0f, 0.0f, 0.3f, 0.8f));
  cloud->push_back(makePoint(1.0f, 0.0f, 0.5f, 0.1f));
  cloud->push_back(makePoint(0.0f, -0.5f, 0.9f, 0.4f));
  cloud->push_back(makePoint(0.0f, 0.5f, 0.4f, 0.95f));
  cloud->push_back(makePoint(0.0f, 0.0f, 0.2f, 0.25f));
  return cloud;
}

ObjectFeatures
featuresOf(const Cloud::Ptr& cloud, const std::vector<pcl::PointIndices>& clusters, int bins,
           const Eigen::Isometry3f& ground_T_sensor = Eigen::Isometry3f::Identity())
{
  ObjectFeatureExtractor<pcl::PointXYZI> extractor;
  extractor.setInputCloud(cloud);
  extractor.setGroundTransform(ground_T_sensor);
  extractor.setHistogramBins(bins);
  ObjectFeatures objects;
  extractor.compute(clusters, objects);
  return objects;
}

TEST(ObjectFeatureExtractor, FivePointClusterByHand)
{
  const ObjectFeatures objects = featuresOf(fivePointCross(), {clusterOf({0, 1, 2, 3, 4})}, 4);
  ASSERT_EQ(objects.values.rows(), 1);
  ASSERT_EQ(objects.values.cols(), 14);
  const auto f = objects.values.row(0);
  EXPECT_NEAR(f[0], 2.0f, 1e-6f);                      // length along x
  EXPECT_NEAR(f[1], 1.0f, 1e-6f);                      // width along y
  EXPECT_FLOAT_EQ(f[2], 0.9f);                         // highest point
  EXPECT_NEAR(f[3], 5.0f / (2.0f * 1.0f * 0.9f), 1e-5f); // density
  EXPECT_FLOAT_EQ(f[4], 0.1f);                         // I_min
  EXPECT_FLOAT_EQ(f[5], 0.95f);                        // I_max
  EXPECT_FLOAT_EQ(f[6], 0.85f);                        // I_r
  EXPECT_NEAR(f[7], 0.5f, 1e-6f);                      // I_μ = 2.5 / 5
  EXPECT_FLOAT_EQ(f[8], 0.4f);                         // I_m
  EXPECT_NEAR(f[9], std::sqrt(0.525f / 5.0f), 1e-6f);  // I_σ: squared deviations sum to 0.525
  // Bins of [0, 1] / 4: 0.1 → 0; 0.25, 0.4 → 1; none in 2; 0.8, 0.95 → 3.
  EXPECT_FLOAT_EQ(f[10], 0.2f);
  EXPECT_FLOAT_EQ(f[11], 0.4f);
  EXPECT_FLOAT_EQ(f[12], 0.0f);
  EXPECT_FLOAT_EQ(f[13], 0.4f);
  ASSERT_EQ(objects.boxes.size(), 1u);
  EXPECT_NEAR(objects.boxes[0].centre.norm(), 0.0f, 1e-6f);
}

// The same cluster seen by a sensor 1.2 m up, pitched 20° down and rolled: the features are
// those of the ground-frame points.
TEST(ObjectFeatureExtractor, FeaturesAreThoseOfTheGroundFrame)
{
  const Eigen::Isometry3f ground_T_sensor = pcl_terrain::GroundPlane::fromMounting(1.2f, 0.35f, 0.1f).groundFromSensor();
  auto sensor_cloud = fivePointCross();
  for (auto& point : *sensor_cloud)
    point.getVector3fMap() = ground_T_sensor.inverse() * point.getVector3fMap();
  const ObjectFeatures seen = featuresOf(sensor_cloud, {clusterOf({0, 1, 2, 3, 4})}, 4, ground_T_sensor);
  const ObjectFeatures truth = featuresOf(fivePointCross(), {clusterOf({0, 1, 2, 3, 4})}, 4);
  EXPECT_TRUE(seen.values.isApprox(truth.values, 1e-5f)) << seen.values << "\n" << truth.values;
}

TEST(ObjectFeatureExtractor, SinglePointClusterHasAFiniteDensity)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(1.0f, 2.0f, 0.5f, 0.3f));
  const ObjectFeatures objects = featuresOf(cloud, {clusterOf({0})}, pcl_terrain::default_object_histogram_bins);
  ASSERT_EQ(objects.values.cols(), 24);
  const auto f = objects.values.row(0);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.0f);
  EXPECT_EQ(f[2], 0.5f);
  EXPECT_NEAR(f[3], 1.0f / (0.01f * 0.01f * 0.5f), 1e-1f); // each dimension at least 1 cm
  for (int i = 4; i <= 8; ++i)
    EXPECT_FLOAT_EQ(f[i], i == 6 ? 0.0f : 0.3f) << i;
  EXPECT_EQ(f[9], 0.0f);
  for (int b = 0; b < 14; ++b)
    EXPECT_EQ(f[10 + b], b == 4 ? 1.0f : 0.0f) << b; // floor(0.3 · 14) = 4
}

TEST(ObjectFeatureExtractor, IntensitiesOutsideTheRangeGoToTheEndBins)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(0.0f, 0.0f, 0.5f, -0.2f));
  cloud->push_back(makePoint(0.1f, 0.0f, 0.5f, 1.0f));
  cloud->push_back(makePoint(0.2f, 0.0f, 0.5f, 7.0f));
  cloud->push_back(makePoint(0.3f, 0.0f, 0.5f, 0.5f));
  const Eigen::RowVectorXf f = featuresOf(cloud, {clusterOf({0, 1, 2, 3})}, 2).values.row(0);
  EXPECT_FLOAT_EQ(f[10], 0.25f);
  EXPECT_FLOAT_EQ(f[11], 0.75f);
}

TEST(ObjectFeatureExtractor, NoClustersGiveNoRows)
{
  const ObjectFeatures objects = featuresOf(fivePointCross(), {}, 14);
  EXPECT_EQ(objects.values.rows(), 0);
  EXPECT_EQ(objects.values.cols(), 24);
  EXPECT_TRUE(objects.boxes.empty());
}

TEST(ObjectFeatureExtractor, BadClustersAreNamed)
{
  using pcl_terrain::InvalidInput;
  auto cloud = fivePointCross();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { featuresOf(cloud, {clusterOf({0}), clusterOf({})}, 4); }),
            "[pcl_terrain::ObjectFeatureExtractor::compute] cluster 1 has 0 points; expected at least 1");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { featuresOf(cloud, {clusterOf({0, 5})}, 4); }),
            "[pcl_terrain::ObjectFeatureExtractor::compute] cluster 0 refers to point 5 of a cloud with 5 points; "
            "expected indices into the input cloud");
  (*cloud)[2].intensity = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { featuresOf(cloud, {clusterOf({0, 1, 2})}, 4); }),
            "[pcl_terrain::ObjectFeatureExtractor::compute] cluster 0 holds point 2, which is not finite; "
            "expected the finite points of a clustering");
}

TEST(ObjectFeatureExtractor, InvalidParametersAreNamed)
{
  using pcl_terrain::InvalidParameter;
  ObjectFeatureExtractor<pcl::PointXYZI> extractor;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { extractor.setHistogramBins(0); }),
            "[pcl_terrain::ObjectFeatureExtractor::setHistogramBins] histogram_bins = 0; expected >= 1");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { extractor.setIntensityRange(1.0f, 1.0f); }),
            "[pcl_terrain::ObjectFeatureExtractor::setIntensityRange] intensity_high = 1; expected > 1");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { extractor.setIntensityRange(std::nanf(""), 1.0f); }),
            "[pcl_terrain::ObjectFeatureExtractor::setIntensityRange] intensity_low = nan; expected a finite value");
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { extractor.setMinExtent(0.0f); }),
            "[pcl_terrain::ObjectFeatureExtractor::setMinExtent] min_extent = 0; expected > 0");
  ObjectFeatures objects;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { extractor.compute({}, objects); }),
            "[pcl_terrain::ObjectFeatureExtractor::compute] no input cloud set");
}

TEST(ObjectFeatureNames, TenPlusBinsColumnsAndAFeatureSetPerBinCount)
{
  const auto names = pcl_terrain::objectFeatureNames(3);
  EXPECT_EQ(names, (std::vector<std::string>{"length", "width", "height", "density", "i_min", "i_max", "i_range",
                                              "i_mean", "i_median", "i_sigma", "h_1", "h_2", "h_3"}));
  EXPECT_EQ(pcl_terrain::objectFeatureSet(14), "object b=14");
  const auto schema = pcl_terrain::objectModelSchema(14);
  EXPECT_EQ(schema.feature_names.size(), 24u);
  EXPECT_EQ(schema.class_names, (std::vector<std::string>{"bench", "birch", "boxwood", "car", "roses", "stone"}));
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([] { pcl_terrain::objectFeatureNames(0); }),
            "[pcl_terrain::objectFeatureNames] histogram_bins = 0; expected >= 1");
}

} // namespace
