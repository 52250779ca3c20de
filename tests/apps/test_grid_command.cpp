// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain grid` run as a user would: through the built executable, checking its outputs.

#include "run_tool.h"
#include "scratch_directory.h"

#include <pcl_terrain/io/grid_output.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <pcl/io/pcd_io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using pcl_terrain::test::ToolResult;
using pcl_terrain::test::runTool;

std::string
readText(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string sample_frame = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/data/fx6_campus_frame.pcd";

class GridCommand : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** Writes an unorganized PCD of the given points. */
  std::string
  writePcd(const std::string& name, const std::vector<pcl::PointXYZI>& points) const
  {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    for (const auto& p : points)
      cloud.push_back(p);
    cloud.is_dense = false;
    const std::string path = (dir_ / name).string();
    pcl_terrain::io::writeLabeledPcd(path, cloud, {});
    return path;
  }
};

TEST_F(GridCommand, WritesCsvPngCloudAndReportForTheSampleFrame)
{
  const fs::path out = dir_ / "out";
  const ToolResult result = runTool("grid " + sample_frame + " --save-cloud -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;

  const json report = json::parse(readText(out / "report.json"));
  ASSERT_EQ(report["frames"].size(), 1u);
  const json& frame = report["frames"][0];
  EXPECT_EQ(frame["status"], "ok");
  EXPECT_EQ(frame["points"]["input"], 29 * 59);
  EXPECT_LT(frame["points"]["kept"].get<int>(), frame["points"]["valid"].get<int>());
  // The sample was scanned 0.5 m above flat ground.
  EXPECT_NEAR(frame["ground"]["distance_m"].get<double>(), 0.5, 0.03);
  EXPECT_EQ(frame["cells"]["total"], 40 * 40);

  // One CSV row per non-empty cell, with ground truth from the PCD's label field.
  std::istringstream csv(readText(out / "fx6_campus_frame.cells.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("cell,row,col,x,y,h_max,h_sigma,i_min,i_max,i_range,i_mean,i_median,i_sigma,distance,"
                       "incidence_angle,n_points,obstacle,classifiable,ground_truth",
                       0),
            0u);
  int rows = 0, asphalt = 0;
  while (std::getline(csv, line)) {
    ++rows;
    asphalt += line.find(",asphalt") != std::string::npos;
  }
  EXPECT_EQ(rows, frame["cells"]["non_empty"].get<int>());
  EXPECT_EQ(asphalt, frame["ground_truth_cells"]["asphalt"].get<int>());
  EXPECT_GT(asphalt, 0);

  const cv::Mat png = cv::imread((out / "fx6_campus_frame.grid.png").string());
  ASSERT_FALSE(png.empty());
  EXPECT_GT(png.cols, png.rows); // three panels side by side

  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((out / "fx6_campus_frame.cloud.pcd").string(), cloud), 0);
  EXPECT_EQ(cloud.width, 29u);
  EXPECT_EQ(cloud.height, 59u);
  std::vector<std::string> names;
  for (const auto& field : cloud.fields)
    names.push_back(field.name);
  EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "intensity", "cell", "label", "status"}));
  // No temporary file is left behind.
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST_F(GridCommand, ReportsAFailingInputAndStillWritesTheOthers)
{
  const fs::path truncated = dir_ / "truncated.bin";
  std::ofstream(truncated, std::ios::binary) << std::string(21, '\0'); // not a multiple of 16
  const fs::path out = dir_ / "out";
  const ToolResult result = runTool("grid " + truncated.string() + " " + sample_frame + " -o " + out.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("truncated.bin"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("1 of 2 inputs failed"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::exists(out / "fx6_campus_frame.cells.csv"));
  EXPECT_FALSE(fs::exists(out / "truncated.cells.csv"));
  const json report = json::parse(readText(out / "report.json"));
  EXPECT_EQ(report["failed"], 1);
  EXPECT_EQ(report["frames"][0]["status"], "failed");
  EXPECT_NE(report["frames"][0]["error"].get<std::string>().find("truncated.bin"), std::string::npos);
  EXPECT_EQ(report["frames"][1]["status"], "ok");
}

TEST_F(GridCommand, EmptyAndAllInvalidCloudsGiveEmptyGrids)
{
  const std::string empty = writePcd("empty.pcd", {});
  pcl::PointXYZI zero_intensity;
  zero_intensity.getVector3fMap() = Eigen::Vector3f(1.0f, 0.0f, -0.5f);
  zero_intensity.intensity = 0.0f;
  const std::string invalid = writePcd("invalid.pcd", std::vector<pcl::PointXYZI>(50, zero_intensity));
  const fs::path out = dir_ / "out";
  const ToolResult result = runTool("grid " + empty + " " + invalid + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json report = json::parse(readText(out / "report.json"));
  for (const auto& frame : report["frames"]) {
    EXPECT_EQ(frame["status"], "ok");
    EXPECT_EQ(frame["points"]["kept"], 0);
    EXPECT_EQ(frame["cells"]["non_empty"], 0);
  }
  EXPECT_EQ(report["frames"][1]["points"]["input"], 50);
}

TEST_F(GridCommand, NoGroundPlaneIsAnErrorNamingTheFile)
{
  // Two valid points cannot define a plane, and there is no mounting to fall back on.
  pcl::PointXYZI a, b;
  a.getVector3fMap() = Eigen::Vector3f(1.0f, 0.0f, -0.5f);
  b.getVector3fMap() = Eigen::Vector3f(1.05f, 0.0f, -0.5f);
  a.intensity = b.intensity = 0.3f;
  std::vector<pcl::PointXYZI> points;
  for (int i = 0; i < 4; ++i)
    points.push_back(i % 2 ? a : b);
  const std::string path = writePcd("line.pcd", points);
  const ToolResult result = runTool("grid " + path + " -o " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("line.pcd: no ground plane found"), std::string::npos) << result.output;
}

TEST_F(GridCommand, NonFiniteCoordinatesInABinAreAnErrorNamingFileAndRecord)
{
  const float record[8] = {1.0f, 0.0f, -0.5f, 0.3f, std::numeric_limits<float>::infinity(), 0.0f, -0.5f, 0.3f};
  const fs::path scan = dir_ / "inf.bin";
  std::ofstream(scan, std::ios::binary).write(reinterpret_cast<const char*>(record), sizeof(record));
  const ToolResult result = runTool("grid " + scan.string() + " -o " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("inf.bin: record 1 (byte 16) holds a non-finite value"), std::string::npos)
      << result.output;
}

TEST_F(GridCommand, BadConfigNamesFileLineAndKey)
{
  const fs::path config = dir_ / "bad.yaml";
  std::ofstream(config) << "filter:\n  radius: 0.15\ngrid:\n  cell_size: -0.2\n";
  ToolResult result = runTool("grid " + sample_frame + " -c " + config.string() + " -o " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("bad.yaml:4: [pcl_terrain::GridGeometry] grid.cell_size = -0.2; expected > 0"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json"));

  std::ofstream(config) << "filter:\n  raduis: 0.15\n";
  result = runTool("grid " + sample_frame + " -c " + config.string() + " -o " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("bad.yaml:2: unknown key 'filter.raduis'"), std::string::npos) << result.output;

  std::ofstream(config) << "grid:\n  min_points: ten\n";
  result = runTool("grid " + sample_frame + " -c " + config.string() + " -o " + (dir_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("bad.yaml:2: grid.min_points: expected an integer, got 'ten'"), std::string::npos)
      << result.output;
}

TEST_F(GridCommand, HelpHasExamplesAndUsageErrorsExitTwo)
{
  ToolResult result = runTool("grid --help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("Examples:"), std::string::npos);
  result = runTool("grid");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  result = runTool("grid " + (dir_ / "missing.pcd").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
}

TEST_F(GridCommand, SemanticKittiScanWithLabels)
{
  const fs::path scan = fs::path(PCL_TERRAIN_SHARED_DATA_DIR) / "semantickitti-00-mini" / "velodyne" / "000000.bin";
  if (!fs::exists(scan))
    GTEST_SKIP() << scan << " not found: the shared real data is absent";
  const fs::path out = dir_ / "out";
  const std::string config = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/semantickitti.yaml";
  const ToolResult result = runTool("grid " + scan.string() + " -c " + config + " --no-png -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json frame = json::parse(readText(out / "report.json"))["frames"][0];
  // HDL-64E about 1.73 m above the road (KITTI's set-up).
  EXPECT_NEAR(frame["ground"]["distance_m"].get<double>(), 1.73, 0.1);
  EXPECT_GT(frame["ground_truth_cells"]["road"].get<int>(), 100);
  EXPECT_GT(frame["ground_truth_cells"]["sidewalk"].get<int>(), 50);
}

} // namespace
