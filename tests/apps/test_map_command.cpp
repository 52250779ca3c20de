// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain map` run as a user would: train on the bundled drive, map it, read the map back.
#include <pcl_terrain/io/map_io.h>

#include "run_tool.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;
constexpr auto npos = std::string::npos;

class MapCommand : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("pcl_terrain_map_command_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void
  TearDown() override
  {
    fs::remove_all(dir_);
  }
  fs::path dir_;
  const std::string drive_ = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";
  const std::string config_ = " -c " + std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/fx6_dataset2.yaml";
};

TEST_F(MapCommand, MapsADriveIntoADirectoryThatLoadsBackWithTheModelsClasses)
{
  const std::string model = (dir_ / "lidar.forest").string();
  const auto train = runTool("train " + drive_ + config_ + " --classes asphalt,cobblestones --trees 10 --spatial -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const fs::path out = dir_ / "map";
  const auto mapped = runTool("map " + drive_ + " -m " + model + " --spatial --true-poses" + config_ + " -o " + out.string());
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;
  EXPECT_NE(mapped.output.find("frame 43/43: "), npos) << mapped.output;

  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["frames"], 43);
  EXPECT_EQ(report["failed"], 0);
  EXPECT_EQ(report["poses"], "true");
  EXPECT_GT(report["scored_cells"].get<int>(), 100);
  // Trained on this drive: the map must be mostly right (a floor for the wiring, not a result).
  EXPECT_GT(report["classification_rate"].get<double>(), 0.7);

  const pcl_terrain::TerrainMap map = pcl_terrain::io::loadTerrainMap(out.string(), {"asphalt", "cobblestones"});
  EXPECT_EQ(map.size().x(), report["map"]["size"][0].get<int>());
  for (const char* file : {"classes.png", "elevation.png", "obstacles.pgm", "obstacles.yaml", "terrain.tif"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  EXPECT_NE(pcl_terrain::io::readMapConfig(out.string()).find("mounting:"), npos);
}

TEST_F(MapCommand, CompareScoresTheFourMethodsOnTheSameCellsAndWritesTheMapGrowing)
{
  const std::string model = (dir_ / "crf.forest").string();
  const auto train = runTool("train " + drive_ + config_ + " --trees 10 --spatial -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const fs::path out = dir_ / "compare";
  const auto mapped = runTool("map " + drive_ + " -m " + model + " --spatial --compare --png-every 20" + config_ + " -o " + out.string());
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["poses"], "odometry");
  EXPECT_EQ(report["labelled_frames"], 43);
  const auto& methods = report["methods"];
  EXPECT_EQ(methods["scored_frames"], 43);
  EXPECT_GT(methods["scored_cells"].get<int>(), 1000);
  for (const char* method : {"cellwise", "spatial", "temporal", "spatio_temporal"}) {
    ASSERT_TRUE(methods[method].is_number()) << method;
    EXPECT_GT(methods[method].get<double>(), 0.3) << method;
    EXPECT_LE(methods[method].get<double>(), 1.0) << method;
  }
  // The map fused without Eq. 6.7, beside the spatio-temporal one.
  EXPECT_TRUE(fs::is_regular_file(out / "temporal" / "map.yaml"));
  EXPECT_TRUE(report["temporal_map"]["classification_rate"].is_number());
  // The bundled drive carries its true elevation: the heights are scored.
  EXPECT_TRUE(report["elevation_rmse_m"].is_number()) << report.dump(2);
  EXPECT_GT(report["elevation_cells"].get<int>(), 100);
  EXPECT_TRUE(report.contains("obstacle_precision"));
  EXPECT_TRUE(report.contains("obstacle_recall"));
  // After frames 20, 40 and 43.
  for (const char* png : {"map_000020.png", "map_000040.png", "map_000043.png"})
    EXPECT_TRUE(fs::is_regular_file(out / "growth" / png)) << png;
}

TEST_F(MapCommand, BadInputsExitWithClearMessages)
{
  const std::string model = (dir_ / "lidar.forest").string();
  const auto train = runTool("train " + drive_ + config_ + " --classes asphalt,cobblestones --trees 5 -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const auto no_crf = runTool("map " + drive_ + " -m " + model + " --compare -o " + (dir_ / "m").string());
  EXPECT_EQ(no_crf.exit_code, 1);
  EXPECT_NE(no_crf.output.find("map --compare: the four methods of Tab. 6.1 need the CRF; expected --spatial"), npos) << no_crf.output;
  // Cloud files carry no pose: every frame is reported, and nothing is mapped.
  const fs::path clouds = dir_ / "clouds";
  fs::create_directories(clouds);
  fs::copy_file(drive_ + "/frames/000000.pcd", clouds / "a.pcd");
  const auto no_pose = runTool("map " + clouds.string() + " -m " + model + " -o " + (dir_ / "m").string());
  EXPECT_EQ(no_pose.exit_code, 1);
  EXPECT_NE(no_pose.output.find("a.pcd: no odometry or true pose; expected a drive frame or a sequence with poses.txt"), npos)
      << no_pose.output;
  EXPECT_NE(no_pose.output.find("no frame could be mapped"), npos) << no_pose.output;
  const auto no_output = runTool("map " + drive_ + " -m " + drive_ + "/drive.yaml");
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
}

} // namespace
