// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <kitti_scan.h>
#include <run_tool.h>
#include <scratch_directory.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/training/object_data.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

const std::string samples_dir = PCL_TERRAIN_SAMPLES_DIR;

// Two labelled cars (instances 5 and 6), two trunks 3 m apart without instance ids, ground.
pcl_terrain::io::LabeledCloud
labelledScene()
{
  pcl_terrain::io::LabeledCloud scene;
  scene.source = "scene";
  scene.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  scene.class_names = {"car", "trunk"};
  const auto add = [&](float x, float y, int label, int instance) {
    scene.cloud->push_back(makePoint(x, y, 1.0f));
    scene.labels.push_back(label);
    scene.instances.push_back(instance);
  };
  add(0.0f, 0.0f, 0, 5);
  add(0.1f, 0.0f, 0, 5);
  add(9.0f, 0.0f, 0, 6);
  add(5.0f, 5.0f, 1, 0);
  add(5.0f, 5.3f, 1, 0); // 0.3 m from the previous one: the same trunk
  add(5.0f, 8.3f, 1, 0); // 3 m on: another trunk
  add(2.0f, 2.0f, pcl_terrain::no_class, 0);
  return scene;
}

TEST(ObjectTruthOf, InstancesWhereLabelledAndConnectedPartsElsewhere)
{
  const pcl_terrain::ObjectTruth truth = pcl_terrain::training::objectTruthOf(labelledScene(), 0.5f);
  EXPECT_EQ(truth.instance, (std::vector<int>{0, 0, 1, 2, 2, 3, -1}));
  EXPECT_EQ(truth.object_class, (std::vector<int>{0, 0, 0, 1, 1, 1, pcl_terrain::no_class}));
  EXPECT_EQ(truth.class_names, (std::vector<std::string>{"car", "trunk"}));
}

TEST(ObjectTruthOf, UnlabelledCloudsAreRejected)
{
  auto scene = labelledScene();
  scene.labels.clear();
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::training::objectTruthOf(scene); }),
            "scene: no labels; expected a labelled cloud for object samples");
  scene = labelledScene();
  scene.instances.pop_back();
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::training::objectTruthOf(scene); }),
            "scene: 6 instance ids for 7 points; expected one per point");
}

// A short simulated drive past the object park: every sample's group is one true object, whose
// class the sample carries; the clusters are pure.
TEST(LoadObjectSamples, SimulatedDriveGivesSamplesGroupedByTrueObject)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path drive = scratch.path() / "drive";
  const auto simulated = pcl_terrain::test::runTool("simulate " + samples_dir +
                                                    "/worlds/object_park.yaml --seed 3 --no-camera --frames 160 -o " +
                                                    drive.string());
  ASSERT_EQ(simulated.exit_code, 0) << simulated.output;

  pcl_terrain::training::ObjectDataOptions options;
  std::vector<std::string> reported;
  const auto collector = pcl_terrain::training::loadObjectSamples(
      {drive.string()}, options, [&](const std::string& input, int, const std::string& error) {
        reported.push_back(input + (error.empty() ? "" : ": " + error));
      });
  EXPECT_EQ(reported, std::vector<std::string>{drive.string()});
  const auto& samples = collector.samples();
  ASSERT_GT(samples.size(), 50);
  EXPECT_EQ(samples.schema.feature_set, "object b=14");
  EXPECT_EQ(samples.schema.class_names, pcl_terrain::objectClassNames());
  // One class per object, and objects named after the drive.
  std::vector<std::set<int>> classes_of_group(samples.group_names.size());
  for (int i = 0; i < samples.size(); ++i)
    classes_of_group[static_cast<std::size_t>(samples.groups[static_cast<std::size_t>(i)])].insert(
        samples.labels[static_cast<std::size_t>(i)]);
  for (std::size_t g = 0; g < classes_of_group.size(); ++g) {
    EXPECT_EQ(classes_of_group[g].size(), 1u) << samples.group_names[g];
    EXPECT_EQ(samples.group_names[g].rfind(drive.string() + "#", 0), 0u);
  }
  EXPECT_GE(samples.group_names.size(), 3u);
  // Clusters are pure; objects come in pieces at the FX6's resolution (docs/objects.md).
  EXPECT_GT(collector.scores().purity(), 0.9);
  EXPECT_GT(collector.scores().completeness(), 0.0);
  EXPECT_LE(collector.scores().completeness(), 1.0);
  fs::remove_all(drive);
}

TEST(LoadObjectSamples, SemanticKittiScanGivesCarsTrunksAndPoles)
{
  const std::string scan = pcl_terrain_test::kittiScanPath();
  if (!fs::exists(scan))
    GTEST_SKIP() << pcl_terrain_test::missingDataMessage(scan);
  pcl_terrain::training::ObjectDataOptions options;
  options.config_file = samples_dir + "/config/semantickitti.yaml";
  const auto collector = pcl_terrain::training::loadObjectSamples({scan}, options);
  const auto& samples = collector.samples();
  EXPECT_EQ(samples.schema.class_names,
            (std::vector<std::string>{"car", "person", "trunk", "pole", "traffic-sign"}));
  std::set<int> labels(samples.labels.begin(), samples.labels.end());
  EXPECT_TRUE(labels.count(0)) << "cars";
  EXPECT_GE(labels.size(), 3u);
  EXPECT_GT(collector.scores().purity(), 0.5);
  EXPECT_LE(collector.scores().purity(), 1.0);
}

TEST(LoadObjectSamples, FailingInputsAreReportedAndAnEmptySetIsRefused)
{
  std::vector<std::string> errors;
  pcl_terrain::training::ObjectDataOptions options;
  options.classes = {"car"};
  const auto call = [&] {
    pcl_terrain::training::loadObjectSamples({"/nonexistent/scan.bin"}, options,
                                       [&](const std::string&, int, const std::string& error) { errors.push_back(error); });
  };
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>(call),
            "[pcl_terrain::training::loadObjectSamples] no object samples in the inputs (empty training set)");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("/nonexistent/scan.bin"), std::string::npos) << errors[0];
}

} // namespace
