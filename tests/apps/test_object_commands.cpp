// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain classify --objects` and `map --object-model` run as a user would (§6.6).
#include <pcl_terrain/io/map_io.h>

#include "run_tool.h"
#include "scratch_directory.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;
const std::string samples_dir = PCL_TERRAIN_SAMPLES_DIR;

class ObjectCommands : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** A short drive past the object park (its first 20 m: no birch or roses yet) and an object
   * forest trained on three of its classes. */
  std::string
  objectModel()
  {
    const std::string drive = (dir_ / "park").string();
    const auto simulated =
        runTool("simulate " + samples_dir + "/worlds/object_park.yaml --seed 3 --no-camera --frames 160 -o " + drive);
    EXPECT_EQ(simulated.exit_code, 0) << simulated.output;
    const std::string model = (dir_ / "objects.forest").string();
    const auto trained = runTool("train " + drive + " --objects --classes boxwood,car,stone --bins 6 --trees 10 -o " + model);
    EXPECT_EQ(trained.exit_code, 0) << trained.output;
    return model;
  }
};

TEST_F(ObjectCommands, ClassifyWritesTheObjectsOfEachFrameAsCsvJsonPcdAndPng)
{
  const std::string model = objectModel();
  const fs::path out = dir_ / "classified";
  const auto run = runTool("classify " + (dir_ / "park").string() + " --objects -m " + model + " -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream report_file(out / "report.json");
  const auto report = nlohmann::json::parse(report_file);
  EXPECT_EQ(report["objects"], true);
  ASSERT_EQ(report["frames"].size(), 160u);
  int objects_seen = 0;
  for (const auto& frame : report["frames"]) {
    const int objects = frame["objects"].get<int>();
    objects_seen += objects;
    // The CSV: a header and one row per object; the JSON: the same objects, with their boxes.
    std::ifstream csv(frame["outputs"]["csv"].get<std::string>());
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header, "object,points,centre_x,centre_y,yaw_rad,length_m,width_m,height_m,class,p_boxwood,p_car,p_stone");
    int rows = 0;
    while (std::getline(csv, line))
      ++rows;
    EXPECT_EQ(rows, objects);
    std::ifstream json_file(frame["outputs"]["json"].get<std::string>());
    const auto frame_json = nlohmann::json::parse(json_file);
    ASSERT_EQ(frame_json["objects"].size(), static_cast<std::size_t>(objects));
    std::size_t points = 0;
    for (const auto& object : frame_json["objects"]) {
      EXPECT_EQ(object["box"]["footprint"].size(), 4u);
      double sum = 0.0;
      for (const auto& p : object["probabilities"])
        sum += p.get<double>();
      EXPECT_NEAR(sum, 1.0, 1e-5);
      points += object["points"].get<std::size_t>();
    }
    // The PCD: each object's points carry its index, the others -1.
    pcl::PCLPointCloud2 cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(frame["outputs"]["pcd"].get<std::string>(), cloud), 0);
    ASSERT_EQ(cloud.fields.back().name, "object");
    std::size_t in_objects = 0;
    for (std::size_t i = 0; i < cloud.width * cloud.height; ++i) {
      std::int32_t object = 0;
      std::memcpy(&object, cloud.data.data() + i * cloud.point_step + cloud.fields.back().offset, 4);
      EXPECT_LT(object, objects);
      in_objects += object >= 0 ? 1 : 0;
    }
    EXPECT_EQ(in_objects, points);
    EXPECT_TRUE(fs::exists(frame["outputs"]["png"].get<std::string>()));
  }
  EXPECT_GT(objects_seen, 20);
}

TEST_F(ObjectCommands, MapWithAnObjectModelHasTheObjectLayer)
{
  const std::string objects = objectModel();
  const std::string drive = (dir_ / "park").string();
  // The terrain model of the bundled drive: the park's first 20 m hold no cell of every class.
  const std::string terrain = (dir_ / "lidar.forest").string();
  ASSERT_EQ(runTool("train " + samples_dir + "/drives/campus_default --trees 5 -o " + terrain).exit_code, 0);
  const fs::path out = dir_ / "map";
  const auto mapped = runTool("map " + drive + " -m " + terrain + " --object-model " + objects + " -o " + out.string());
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;
  EXPECT_TRUE(fs::exists(out / "objects.tif"));
  const pcl_terrain::TerrainMap map = pcl_terrain::io::loadTerrainMap(out.string());
  EXPECT_EQ(map.parameters().object_class_names, (std::vector<std::string>{"boxwood", "car", "stone"}));
  EXPECT_FALSE(map.objectProbabilities().array().isNaN().all()); // cells under the park's objects
}

TEST_F(ObjectCommands, BadModelsAndOptionsAreNamed)
{
  const std::string drive = samples_dir + "/drives/campus_default";
  const std::string terrain = (dir_ / "lidar.forest").string();
  ASSERT_EQ(runTool("train " + drive + " --trees 5 -o " + terrain).exit_code, 0);
  const auto wrong_model = runTool("classify " + drive + " --objects -m " + terrain + " -o " + (dir_ / "o").string());
  EXPECT_EQ(wrong_model.exit_code, 1);
  // Trained on a drive without -f: the recommended LiDAR set.
  EXPECT_NE(wrong_model.output.find(terrain + ": feature set 'lidar_context_wide'; expected an object model (train --objects)"),
            std::string::npos)
      << wrong_model.output;
  const auto wrong_map = runTool("map " + drive + " -m " + terrain + " --object-model " + terrain + " -o " +
                                 (dir_ / "m").string());
  EXPECT_EQ(wrong_map.exit_code, 1);
  EXPECT_NE(wrong_map.output.find("expected an object model"), std::string::npos) << wrong_map.output;
  const auto spatial = runTool("classify " + drive + " --objects --spatial -m " + terrain + " -o " + (dir_ / "o").string());
  EXPECT_EQ(spatial.exit_code, 1);
  EXPECT_NE(spatial.output.find("classify --objects: --spatial, --camera-model and --save-cloud are for terrain models"),
            std::string::npos)
      << spatial.output;
}

} // namespace
