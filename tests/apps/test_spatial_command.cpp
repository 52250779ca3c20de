// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain spatial` run as a user would, on scans of the synthetic campus patch.

#include "run_tool.h"

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using pcl_terrain::test::runTool;

class SpatialCommand : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    // ctest runs the tests of this suite in parallel: one directory each.
    dir_ = fs::temp_directory_path() /
           ("pcl_terrain_spatial_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "scans");
    // Six scans of the same scene with different noise, labelled with the fx6sim classes (its
    // gravel and tiles bands lie beyond the cells with ten points).
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
      pcl_terrain::simulation::AngularScanOptions scan;
      scan.seed = seed;
      const auto frame = pcl_terrain::simulation::scanScene(pcl_terrain::simulation::SyntheticScene::campusPatch(), scan);
      std::vector<std::uint32_t> raw(frame.labels.size());
      for (std::size_t i = 0; i < raw.size(); ++i)
        raw[i] = frame.labels[i] == pcl_terrain::no_class ? 255u : static_cast<std::uint32_t>(frame.labels[i]);
      pcl_terrain::io::writeLabeledPcd((dir_ / "scans" / ("scan" + std::to_string(seed) + ".pcd")).string(), frame.cloud, raw);
    }
    std::ofstream(dir_ / "mounted.yaml") << "ground:\n  mounting: {height: 0.5, pitch_deg: 25}\n";
  }
  void
  TearDown() override
  {
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(SpatialCommand, ReportsCellwiseAndSpatialRatesOnTheSameCells)
{
  const fs::path report = dir_ / "report.json", table = dir_ / "table.md";
  const auto [code, output] =
      runTool("spatial " + (dir_ / "scans").string() + " -c " + (dir_ / "mounted.yaml").string() +
          " --classes asphalt,cobblestones,grass --tile-cells 40 --folds 3 --trees 20 --report " +
          report.string() + " --markdown " + table.string());
  ASSERT_EQ(code, 0) << output;
  std::ifstream in(report);
  const json result = json::parse(in);
  EXPECT_EQ(result["tiles"], 6);
  for (const char* method : {"cellwise", "crf_eq_5_1", "crf_eq_5_2", "mrf_cellwise", "mrf"}) {
    const double rate = result[method]["classification_rate"].get<double>();
    EXPECT_GE(rate, 0.0) << method;
    EXPECT_LE(rate, 1.0) << method;
    EXPECT_EQ(result[method]["confusion_matrix"].size(), 3u) << method;
  }
  EXPECT_DOUBLE_EQ(result["cellwise_classification_rate"].get<double>(),
                   result["cellwise"]["classification_rate"].get<double>());
  EXPECT_DOUBLE_EQ(result["classification_rate"].get<double>(), result["crf_eq_5_2"]["classification_rate"].get<double>());
  // The confusion matrices count the same cells for every method.
  long cells = 0;
  for (const auto& row : result["cellwise"]["confusion_matrix"])
    for (const auto& count : row)
      cells += count.get<long>();
  EXPECT_EQ(cells, result["cells"].get<long>());
  std::stringstream markdown;
  markdown << std::ifstream(table).rdbuf();
  EXPECT_NE(markdown.str().find("| CRF with Eq. 5.2"), std::string::npos);
}

TEST_F(SpatialCommand, UnknownClassAndUnlabelledInputAreErrors)
{
  const auto lava = runTool("spatial " + (dir_ / "scans").string() + " --classes asphalt,lava --folds 2");
  EXPECT_EQ(lava.exit_code, 1);
  EXPECT_NE(lava.output.find("--classes: 'lava' is not a class of the label map"), std::string::npos) << lava.output;

  pcl::PointCloud<pcl::PointXYZI> cloud(2, 1);
  pcl_terrain::io::writeLabeledPcd((dir_ / "unlabelled.pcd").string(), cloud, {});
  const auto unlabelled = runTool("spatial " + (dir_ / "unlabelled.pcd").string() + " --classes asphalt --folds 2");
  EXPECT_EQ(unlabelled.exit_code, 1);
  EXPECT_NE(unlabelled.output.find("unlabelled.pcd: has no labels"), std::string::npos) << unlabelled.output;
}

} // namespace
