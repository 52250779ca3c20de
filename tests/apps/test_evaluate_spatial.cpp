// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain evaluate --spatial` and `train --spatial` / `classify --spatial` run as a user would,
// on scans of the synthetic campus patch.

#include "run_tool.h"
#include "scratch_directory.h"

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

class SpatialCommands : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  void
  SetUp() override
  {
    // ctest runs the tests of this suite in parallel: one directory each.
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
};

/** The classification rate of §4.6 worked out from a report's confusion matrix (rows: truth): the
 * mean true-positive rate of the classes that have cells. */
double
rateOf(const json& confusion)
{
  double sum = 0.0;
  int present = 0;
  for (std::size_t k = 0; k < confusion.size(); ++k) {
    double row = 0.0;
    for (const auto& count : confusion[k])
      row += count.get<double>();
    if (row > 0.0) {
      sum += confusion[k][k].get<double>() / row;
      ++present;
    }
  }
  return sum / present;
}

TEST_F(SpatialCommands, ReportsCellwiseAndSpatialRatesOnTheSameCells)
{
  const fs::path report = dir_ / "report.json", table = dir_ / "table.md";
  const auto [code, output] =
      runTool("evaluate --spatial " + (dir_ / "scans").string() + " -c " + (dir_ / "mounted.yaml").string() +
          " --classes asphalt,cobblestones,grass --tile-cells 40 --folds 3 --trees 20 --report " +
          report.string() + " --markdown " + table.string());
  ASSERT_EQ(code, 0) << output;
  std::ifstream in(report);
  const json result = json::parse(in);
  EXPECT_EQ(result["tiles"], 6);
  for (const char* method : {"cellwise", "crf_eq_5_1", "crf_eq_5_2", "mrf_cellwise", "mrf"}) {
    EXPECT_EQ(result[method]["confusion_matrix"].size(), 3u) << method;
    EXPECT_NEAR(result[method]["classification_rate"].get<double>(), rateOf(result[method]["confusion_matrix"]), 1e-12)
        << method;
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

TEST_F(SpatialCommands, UnknownClassAndUnlabelledInputAreErrors)
{
  const auto lava = runTool("evaluate --spatial " + (dir_ / "scans").string() + " --classes asphalt,lava --folds 2");
  EXPECT_EQ(lava.exit_code, 1);
  EXPECT_NE(lava.output.find("lava"), std::string::npos) << lava.output;

  pcl::PointCloud<pcl::PointXYZI> cloud(2, 1);
  pcl_terrain::io::writeLabeledPcd((dir_ / "unlabelled.pcd").string(), cloud, {});
  const auto unlabelled = runTool("evaluate --spatial " + (dir_ / "unlabelled.pcd").string() + " --classes asphalt --folds 2");
  EXPECT_EQ(unlabelled.exit_code, 1);
  EXPECT_NE(unlabelled.output.find("unlabelled.pcd"), std::string::npos) << unlabelled.output;
}

TEST_F(SpatialCommands, TrainStoresTheCrfThatClassifyAndEvaluateUse)
{
  const std::string scans = (dir_ / "scans").string(), config = " -c " + (dir_ / "mounted.yaml").string();
  const std::string model = (dir_ / "crf.forest").string(), plain = (dir_ / "plain.forest").string();
  const std::string classes = " --classes asphalt,cobblestones,grass --trees 20";
  const auto train = runTool("train " + scans + config + classes + " --spatial --tile-cells 20 --spatial-folds 3 -o " + model +
                             " --report " + (dir_ / "train.json").string());
  ASSERT_EQ(train.exit_code, 0) << train.output;
  std::ifstream train_in(dir_ / "train.json");
  const json trained = json::parse(train_in);
  EXPECT_EQ(trained["spatial"]["energy"], "eq_5_2");
  EXPECT_GT(trained["spatial"]["lambda"].get<double>(), 0.0);

  const fs::path out = dir_ / "classified";
  const auto classify = runTool("classify " + scans + "/scan1.pcd -m " + model + config + " --spatial -o " + out.string());
  ASSERT_EQ(classify.exit_code, 0) << classify.output;
  std::ifstream report_in(out / "report.json");
  const json frame = json::parse(report_in)["frames"][0];
  EXPECT_EQ(frame["crf"]["variables"].get<int>(), frame["lidar_cells"].get<int>()); // every classified cell
  EXPECT_LE(frame["crf"]["energy"].get<double>(), frame["crf"]["initial_energy"].get<double>());
  // scan1 is one of the training scans: its cells are classified far better than the 1/3 of chance.
  for (const char* rate : {"classification_rate", "cellwise_classification_rate"})
    EXPECT_GT(frame[rate].get<double>(), 0.8) << rate;
  // The table holds the CRF's class and the Eq. 6.7 probabilities, which sum to 1 per cell.
  std::ifstream csv(out / "scan1.probabilities.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "cell,row,col,x,y,predicted,spatial,p_asphalt,p_cobblestones,p_grass,"
                    "p_crf_asphalt,p_crf_cobblestones,p_crf_grass");
  int rows = 0;
  while (std::getline(csv, row)) {
    std::stringstream fields(row);
    std::string field;
    std::vector<std::string> values;
    while (std::getline(fields, field, ','))
      values.push_back(field);
    ASSERT_EQ(values.size(), 13u);
    EXPECT_NEAR(std::stod(values[10]) + std::stod(values[11]) + std::stod(values[12]), 1.0, 1e-4) << row;
    ++rows;
  }
  EXPECT_EQ(rows, frame["lidar_cells"].get<int>());
  EXPECT_TRUE(fs::exists(out / "scan1.classes.png"));

  const fs::path report = dir_ / "test.json";
  const auto evaluate = runTool("evaluate --spatial --model " + model + " --test " + scans + config + " --report " +
                                report.string());
  ASSERT_EQ(evaluate.exit_code, 0) << evaluate.output;
  std::ifstream evaluate_in(report);
  const json tested = json::parse(evaluate_in);
  EXPECT_EQ(tested["grids"], 6);
  EXPECT_NEAR(tested["classification_rate"].get<double>(), rateOf(tested["crf"]["confusion_matrix"]), 1e-12);
  EXPECT_DOUBLE_EQ(tested["cellwise_classification_rate"].get<double>(),
                   tested["cellwise"]["classification_rate"].get<double>());

  // A model without a CRF cannot classify spatially.
  ASSERT_EQ(runTool("train " + scans + config + classes + " -o " + plain).exit_code, 0);
  const auto no_crf = runTool("classify " + scans + "/scan1.pcd -m " + plain + " --spatial -o " + out.string());
  EXPECT_EQ(no_crf.exit_code, 1);
  EXPECT_NE(no_crf.output.find("plain.forest: the model has no spatial part"), std::string::npos) << no_crf.output;
  const auto tile_size = runTool("evaluate --spatial " + scans + " --tile-size 5");
  EXPECT_EQ(tile_size.exit_code, 2) << tile_size.output;
}

} // namespace
