// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <scratch_directory.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/objects/object_classifier.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using pcl_terrain::ClassifiedObjects;
using pcl_terrain::ObjectClassifier;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

const std::vector<std::string> two_classes{"low", "tall"};

// A hand-made scene in the ground frame (ground_T_sensor = identity): ground points at z = 0
// (below the 0.15 m candidate height), a "low" post of 3 × 3 columns of points 0.1 m apart at
// x = 3.0–3.2, y = 0.0–0.2, z = 0.2–0.5, and a "tall" wall of 6 columns 0.1 m apart along y at
// x = 6, y = 2.0–2.5, z = 0.2–1.2; their intensities differ (0.2 and 0.7).
Cloud::Ptr
scene()
{
  auto cloud = pcl::make_shared<Cloud>();
  for (int i = 0; i < 10; ++i)
    for (int j = -5; j <= 5; ++j)
      cloud->push_back(makePoint(1.0f + 0.8f * static_cast<float>(i), 0.5f * static_cast<float>(j), 0.0f, 0.3f));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 4; ++k)
        cloud->push_back(makePoint(3.0f + 0.1f * static_cast<float>(a), 0.1f * static_cast<float>(b),
                                   0.2f + 0.1f * static_cast<float>(k), 0.2f));
  for (int b = 0; b < 6; ++b)
    for (int k = 0; k < 11; ++k)
      cloud->push_back(makePoint(6.0f, 2.0f + 0.1f * static_cast<float>(b), 0.2f + 0.1f * static_cast<float>(k), 0.7f));
  return cloud;
}

pcl::Indices
allOf(const Cloud& cloud)
{
  pcl::Indices all(cloud.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = static_cast<int>(i);
  return all;
}

// A forest over B = 4 that has seen the scene's two objects (each 20 times) as its two classes.
pcl_terrain::RandomForest
sceneForest()
{
  pcl_terrain::ObjectDetectorParameters parameters;
  parameters.histogram_bins = 4;
  pcl_terrain::ObjectDetector detector(parameters);
  const auto cloud = scene();
  const auto objects = detector.detect(cloud, allOf(*cloud), Eigen::Isometry3f::Identity());
  EXPECT_EQ(objects.clusters.size(), 2u);
  pcl_terrain::FeatureMatrix samples(40, objects.features.values.cols());
  std::vector<int> labels;
  for (int i = 0; i < 40; ++i) {
    // Clusters come largest first: the wall (66 points) before the post (36).
    samples.row(i) = objects.features.values.row(i % 2);
    labels.push_back(i % 2 == 0 ? 1 : 0);
  }
  pcl_terrain::RandomForestParameters forest;
  forest.tree_count = 10;
  return pcl_terrain::RandomForest::train(samples, labels, pcl_terrain::objectModelSchema(4, two_classes), forest);
}

ClassifiedObjects
classifiedScene()
{
  ObjectClassifier classifier(sceneForest());
  const auto cloud = scene();
  return classifier.classify(cloud, allOf(*cloud), Eigen::Isometry3f::Identity());
}

TEST(ObjectClassifier, FindsTheBoxesOfTheSceneAndTheirClasses)
{
  ObjectClassifier classifier(sceneForest());
  EXPECT_EQ(classifier.classNames(), two_classes);
  const auto cloud = scene();
  const ClassifiedObjects objects = classifier.classify(cloud, allOf(*cloud), Eigen::Isometry3f::Identity());
  ASSERT_EQ(objects.detected.clusters.size(), 2u);
  EXPECT_EQ(objects.detected.candidates.size(), 36u + 66u); // the ground stays below 0.15 m
  EXPECT_EQ(objects.classes, (std::vector<int>{1, 0}));     // wall tall, post low
  ASSERT_EQ(objects.probabilities.rows(), 2);
  EXPECT_FLOAT_EQ(objects.probabilities(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(objects.probabilities(1, 0), 1.0f);
  // The wall: a line of points along y, so length 0.5 (y), width 0, height 1.2 from the ground.
  const auto& wall = objects.detected.features.boxes[0];
  EXPECT_NEAR(wall.centre.x(), 6.0f, 1e-5f);
  EXPECT_NEAR(wall.centre.y(), 2.25f, 1e-5f);
  EXPECT_NEAR(wall.length_m, 0.5f, 1e-5f);
  EXPECT_NEAR(wall.width_m, 0.0f, 1e-5f);
  EXPECT_NEAR(wall.height_m, 1.2f, 1e-5f);
  const auto& post = objects.detected.features.boxes[1];
  EXPECT_NEAR(post.centre.x(), 3.1f, 1e-5f);
  EXPECT_NEAR(post.centre.y(), 0.1f, 1e-5f);
  EXPECT_NEAR(post.height_m, 0.5f, 1e-5f);
  EXPECT_GE(objects.detect_ms, 0.0);
}

TEST(ObjectClassifier, TakesTheHistogramBinsFromTheModel)
{
  // The detector's default is B = 14; a B = 4 model makes it compute 10 + 4 features.
  EXPECT_EQ(classifiedScene().detected.features.values.cols(), 14);
}

TEST(ObjectClassifier, NothingAboveTheGroundGivesNoObjects)
{
  ObjectClassifier classifier(sceneForest());
  auto flat = pcl::make_shared<Cloud>();
  for (int i = 0; i < 20; ++i)
    flat->push_back(makePoint(1.0f + 0.1f * static_cast<float>(i), 0.0f, 0.05f, 0.3f));
  const ClassifiedObjects objects = classifier.classify(flat, allOf(*flat), Eigen::Isometry3f::Identity());
  EXPECT_TRUE(objects.classes.empty());
  EXPECT_EQ(objects.probabilities.rows(), 0);
  EXPECT_EQ(objects.probabilities.cols(), 2);
}

TEST(ObjectClassifier, ModelOfOtherFeaturesIsRefusedNamingTheFile)
{
  pcl_terrain::FeatureMatrix samples(4, 2);
  samples << 0, 0, 1, 1, 0, 1, 1, 0;
  const auto terrain = pcl_terrain::RandomForest::train(samples, {0, 1, 0, 1}, {"lidar", {"a", "b"}, two_classes});
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>([&] { ObjectClassifier(terrain, {}, "terrain.forest"); }),
            "terrain.forest: feature set 'lidar'; expected an object model (train --objects)");
  EXPECT_EQ(pcl_terrain::objectHistogramBinsOf(pcl_terrain::objectModelSchema(9), "m"), 9);
}

TEST(ObjectTableCsv, OneRowPerObjectWithItsBoxClassAndProbabilities)
{
  const ClassifiedObjects objects = classifiedScene();
  std::istringstream csv(pcl_terrain::io::objectTableCsv(objects, two_classes));
  std::string header, wall, post, end;
  std::getline(csv, header);
  std::getline(csv, wall);
  std::getline(csv, post);
  EXPECT_FALSE(std::getline(csv, end));
  EXPECT_EQ(header, "object,points,centre_x,centre_y,yaw_rad,length_m,width_m,height_m,class,p_low,p_tall");
  EXPECT_EQ(wall.substr(0, 16), "0,66,6,2.25,1.57");
  EXPECT_EQ(wall.substr(wall.size() - 13), ",1.2,tall,0,1") << wall;
  EXPECT_EQ(post.substr(0, 13), "1,36,3.1,0.1,") << post;
  EXPECT_EQ(post.substr(post.size() - 12), ",0.5,low,1,0") << post;
}

TEST(ObjectTableCsv, MismatchedObjectsAreRefused)
{
  ClassifiedObjects objects = classifiedScene();
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([&] { pcl_terrain::io::objectTableCsv(objects, {"low"}); }),
            "[pcl_terrain::io::objectTableCsv] 2 clusters, 2 boxes, 2 classes and 2 x 2 probabilities; expected one "
            "each per cluster over 1 classes");
}

TEST(WriteObjectCloud, EveryPointCarriesItsClusterOrMinusOne)
{
  const auto cloud = scene();
  const ClassifiedObjects objects = classifiedScene();
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path path = scratch.path() / "objects.pcd";
  pcl_terrain::io::writeObjectCloud(path.string(), *cloud, objects.detected.clusters);
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), blob), 0);
  ASSERT_EQ(blob.fields.size(), 5u);
  EXPECT_EQ(blob.fields[4].name, "object");
  ASSERT_EQ(blob.width * blob.height, cloud->size());
  std::vector<int> expected(cloud->size(), -1);
  for (std::size_t o = 0; o < 2; ++o)
    for (const auto index : objects.detected.clusters[o].indices)
      expected[static_cast<std::size_t>(index)] = static_cast<int>(o);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    std::int32_t object = 0;
    std::memcpy(&object, blob.data.data() + i * blob.point_step + blob.fields[4].offset, 4);
    EXPECT_EQ(object, expected[i]) << i;
  }
  EXPECT_EQ(expected[0], -1);   // ground
  EXPECT_EQ(expected[110], 1);  // the post's first point
  EXPECT_EQ(expected.back(), 0); // the wall's last
  fs::remove(path); // a refused write must not create the file
  std::vector<pcl::PointIndices> bad(1);
  bad[0].indices = {5, 1000};
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>(
                [&] { pcl_terrain::io::writeObjectCloud(path.string(), *cloud, bad); }),
            "[pcl_terrain::io::writeObjectCloud] cluster 0 has point 1000; expected an index below 212");
  EXPECT_FALSE(fs::exists(path));
}

} // namespace
