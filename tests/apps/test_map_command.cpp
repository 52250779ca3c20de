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

TEST_F(MapCommand, BadInputsExitWithClearMessages)
{
  const auto not_a_drive = runTool("map " + dir_.string() + " -m " + drive_ + "/drive.yaml -o " + (dir_ / "m").string());
  EXPECT_EQ(not_a_drive.exit_code, 1);
  EXPECT_NE(not_a_drive.output.find("expected one drive directory (with drive.yaml)"), npos) << not_a_drive.output;
  const auto no_output = runTool("map " + drive_ + " -m " + drive_ + "/drive.yaml");
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
}

} // namespace
