// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain map` run as a user would: train on the bundled drive, map it, read the map back.
#include <pcl_terrain/io/map_io.h>

#include "run_tool.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;

class MapCommand : public pcl_terrain_test::ScratchDirectoryTest {
protected:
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
  EXPECT_NE(mapped.output.find("frame 43/43: "), std::string::npos) << mapped.output;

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
  EXPECT_NE(pcl_terrain::io::readMapConfig(out.string()).find("mounting:"), std::string::npos);
}

TEST_F(MapCommand, CompareScoresTheFourMethodsOnTheSameCellsAndWritesTheMapGrowing)
{
  const std::string model = (dir_ / "crf.forest").string();
  const auto train = runTool("train " + drive_ + config_ + " --trees 10 --spatial -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const fs::path out = dir_ / "compare";
  // The window: 2 m x 1 m on the path ahead of the start at (11, 0).
  const auto mapped = runTool("map " + drive_ + " -m " + model + " --spatial --compare --png-every 20 --region 13,-0.5,15,0.5" + config_ +
                              " -o " + out.string());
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
  // Per class, each method's true-positive rates average to its rate (classes without samples null).
  const std::vector<std::string> classes = pcl_terrain::io::loadTerrainMap(out.string()).parameters().class_names;
  for (const char* method : {"cellwise", "spatial", "temporal", "spatio_temporal"}) {
    ASSERT_EQ(methods["per_class"][method].size(), classes.size()) << method;
    double sum = 0.0;
    int sampled = 0;
    for (const std::string& name : classes) {
      const auto& value = methods["per_class"][method][name];
      ASSERT_TRUE(value.is_number() || value.is_null()) << method << " " << name;
      if (value.is_number()) {
        sum += value.get<double>();
        ++sampled;
      }
    }
    ASSERT_GT(sampled, 0) << method;
    EXPECT_NEAR(sum / sampled, methods[method].get<double>(), 1e-12) << method;
  }
  // The region, cropped from both maps and scored alone.
  const auto& region = report["region"];
  EXPECT_EQ(region["window"], nlohmann::json({13.0, -0.5, 15.0, 0.5}));
  // The cells of the map's grid that overlap the window: 10 x 5, or one more where the grid's
  // cell borders do not fall on the window's. Both maps are of one grid.
  const pcl_terrain::TerrainMap whole = pcl_terrain::io::loadTerrainMap(out.string());
  const auto cells = [&](int axis, double from, double to) {
    const double origin = whole.origin()[axis], s = whole.resolution();
    return static_cast<int>(std::ceil((to - origin) / s) - std::floor((from - origin) / s));
  };
  const nlohmann::json size{cells(0, 13.0, 15.0), cells(1, -0.5, 0.5)};
  EXPECT_GE(size[0].get<int>(), 10);
  EXPECT_GE(size[1].get<int>(), 5);
  for (const char* map : {"map", "temporal_map"}) {
    EXPECT_EQ(region[map]["size"], size) << map;
    EXPECT_GT(region[map]["scored_cells"].get<int>(), 0) << map;
    EXPECT_LE(region[map]["scored_cells"].get<int>(), size[0].get<int>() * size[1].get<int>()) << map;
    EXPECT_TRUE(region[map]["classification_rate"].is_number()) << map;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "region.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "temporal" / "region.png"));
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
  EXPECT_NE(no_crf.output.find("map --compare: the four methods of Tab. 6.1 need the CRF; expected --spatial"), std::string::npos) << no_crf.output;
  // Cloud files carry no pose: every frame is reported, and nothing is mapped.
  const fs::path clouds = dir_ / "clouds";
  fs::create_directories(clouds);
  fs::copy_file(drive_ + "/frames/000000.pcd", clouds / "a.pcd");
  const auto no_pose = runTool("map " + clouds.string() + " -m " + model + " -o " + (dir_ / "m").string());
  EXPECT_EQ(no_pose.exit_code, 1);
  EXPECT_NE(no_pose.output.find("a.pcd: no odometry or true pose; expected a drive frame or a sequence with poses.txt"), std::string::npos)
      << no_pose.output;
  EXPECT_NE(no_pose.output.find("no frame could be mapped"), std::string::npos) << no_pose.output;
  // A region that is empty is refused before mapping; one off the map after it.
  const auto empty_region = runTool("map " + drive_ + " -m " + model + " --region 2,0,1,1 -o " + (dir_ / "m").string());
  EXPECT_EQ(empty_region.exit_code, 1);
  EXPECT_NE(empty_region.output.find("--region 2,0,1,1: expected X0,Y0,X1,Y1 in metres of the map frame with X0 < X1 and Y0 < Y1"), std::string::npos)
      << empty_region.output;
  EXPECT_EQ(empty_region.output.find("frame 1/"), std::string::npos) << empty_region.output;
  const auto off_map = runTool("map " + drive_ + " -m " + model + config_ + " --region 500,500,510,510 -o " + (dir_ / "m").string());
  EXPECT_EQ(off_map.exit_code, 1);
  EXPECT_NE(off_map.output.find("window x in [500, 510], y in [500, 510] m is off the map, which covers x in ["), std::string::npos) << off_map.output;
  EXPECT_NE(off_map.output.find("expected a window overlapping the map"), std::string::npos) << off_map.output;
  const auto three_numbers = runTool("map " + drive_ + " -m " + model + " --region 1,2,3 -o " + (dir_ / "m").string());
  EXPECT_EQ(three_numbers.exit_code, 2) << three_numbers.output;
  const auto no_output = runTool("map " + drive_ + " -m " + drive_ + "/drive.yaml");
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
}

} // namespace
