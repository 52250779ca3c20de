// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain localize` run as a user would: two simulated drives of the campus loop, a model and
// a map of the first made with the tool, the second localized on it; bad inputs on small maps
// written through the library.
#include <pcl_terrain/io/map_io.h>

#include "run_tool.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;
constexpr auto npos = std::string::npos;

class LocalizeCommand : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** A LiDAR-only drive of the campus loop (or `world`) at 3 m/s. */
  std::string
  simulate(const std::string& name, int seed, int frames, const std::string& world = "")
  {
    const std::string drive = (dir_ / name).string();
    const auto result = runTool("simulate " + (world.empty() ? world_ : world) + " --seed " + std::to_string(seed) + " --no-camera --speed 3 --frames " +
                                std::to_string(frames) + " -o " + drive);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return drive;
  }

  /** A small drive and a 5-tree model of asphalt and cobblestones on it, for the bad inputs. */
  void
  smallDriveAndModel()
  {
    small_drive_ = simulate("small", 3, 40);
    small_model_ = (dir_ / "small.forest").string();
    const auto train = runTool("train " + small_drive_ + " --trees 5 --classes asphalt,cobblestones -o " + small_model_);
    ASSERT_EQ(train.exit_code, 0) << train.output;
  }

  /** A map of `classes` over x ∈ [-5, 30), y ∈ [-5, 5) (the small drive's start), all of the
   * first class when `with_data`, else without any observed cell. */
  std::string
  writeMap(const std::string& name, const std::vector<std::string>& classes, bool with_data)
  {
    pcl_terrain::TerrainMapParameters parameters;
    parameters.class_names = classes;
    pcl_terrain::TerrainMap map(parameters, pcl_terrain::TerrainMap::Position(-5.0, -5.0), pcl_terrain::TerrainMap::Size(175, 50));
    if (with_data)
      for (int cell = 0; cell < map.cellCount(); ++cell) {
        map.classProbabilities().col(cell).setZero();
        map.classProbabilities()(0, cell) = 1.0f;
        map.observations()[cell] = 1;
      }
    const std::string directory = (dir_ / name).string();
    pcl_terrain::io::saveTerrainMap(map, directory);
    return directory;
  }

  /** Runs localize of the small drive with the small model on `map` plus `extra` options. */
  pcl_terrain::test::ToolResult
  localizeSmall(const std::string& map, const std::string& extra = "")
  {
    return runTool("localize " + small_drive_ + " --map " + map + " -m " + small_model_ + " -o " + (dir_ / "out").string() +
                   " " + extra);
  }

  const std::string world_ = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml";
  std::string small_drive_, small_model_;
};

std::vector<std::string>
csvLines(const fs::path& path)
{
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

std::vector<std::string>
csvFields(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');)
    fields.push_back(field);
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

TEST_F(LocalizeCommand, FollowsASecondDriveOnTheMapOfTheFirstBetterThanOdometryAlone)
{
  // 240 frames at 3 m/s and 8 Hz: 90 m of the 120 m loop, through seven of its terrain segments.
  const std::string mapping = simulate("drive1", 1, 240);
  const std::string localized = simulate("drive2", 2, 240);
  const std::string model = (dir_ / "lidar.forest").string();
  const auto train = runTool("train " + mapping + " --trees 5 -o " + model);
  ASSERT_EQ(train.exit_code, 0) << train.output;
  const std::string map = (dir_ / "map").string();
  // Mapped at the true poses, so that the map is the world and the errors are the filter's own.
  const auto mapped = runTool("map " + mapping + " -m " + model + " --true-poses -o " + map);
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;

  const fs::path out = dir_ / "localized";
  const auto run = runTool("localize " + localized + " --map " + map + " -m " + model + " --png-every 100 -o " + out.string() +
                           " --report " + (dir_ / "report.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("frame 240/240: estimate ("), npos) << run.output;

  std::ifstream in(dir_ / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["frames"], 240);
  EXPECT_EQ(report["failed"], 0);
  EXPECT_EQ(report["scored_frames"], 240);
  EXPECT_NEAR(report["distance_m"].get<double>(), 240 * 3.0 / 8.0, 3.0);
  // Seen at commit time: mean 0.20 m, worst 0.87 m, final 0.43 m, every frame in its true
  // segment; odometry alone mean 0.78 m, worst 1.25 m. The bounds lie between the two.
  EXPECT_TRUE(report["success"].get<bool>());
  EXPECT_DOUBLE_EQ(report["segment_accuracy"].get<double>(), 1.0);
  EXPECT_LT(report["mean_position_error_m"].get<double>(), 0.4);
  EXPECT_GT(report["odometry"]["mean_position_error_m"].get<double>(), 0.6);
  EXPECT_LT(report["max_position_error_m"].get<double>(), 1.1);
  EXPECT_GT(report["odometry"]["max_position_error_m"].get<double>(), 1.1);
  EXPECT_LT(report["final_position_error_m"].get<double>(), 1.0);
  EXPECT_TRUE(report["converged_after_m"].is_null());
  EXPECT_TRUE(report["recovered_after_m"].is_null());
  EXPECT_TRUE(report["odometry"]["converged_after_m"].is_null());
  // Without --object-model: no object term.
  EXPECT_TRUE(report["object_model"].is_null());
  EXPECT_DOUBLE_EQ(report["object_share"].get<double>(), 0.0);
  EXPECT_EQ(report["objects"], 0);
  EXPECT_EQ(report["object_cells"], 0);
  // The mapping drive is named by the map's report.json; mapped at true poses, the odometry
  // drift is its own, not the map's, and is given beside the errors.
  EXPECT_EQ(report["map_drive_odometry_drift"]["drive"], mapping);
  EXPECT_GT(report["map_drive_odometry_drift"]["max_m"].get<double>(), 0.0);

  const std::vector<std::string> lines = csvLines(out / "frames.csv");
  ASSERT_EQ(lines.size(), 241u);
  const std::vector<std::string> header = csvFields(lines[0]);
  EXPECT_EQ(header.size(), 37u);
  EXPECT_EQ(header[0], "frame");
  EXPECT_EQ(header[22], "error_m");
  EXPECT_EQ(header[27], "true_segment");
  EXPECT_EQ(header[28], "estimated_segment");
  for (std::size_t i = 1; i < lines.size(); ++i)
    ASSERT_EQ(csvFields(lines[i]).size(), header.size()) << "row " << i << ": " << lines[i];
  EXPECT_EQ(csvFields(lines[240])[0], "239");
  for (const char* file : {"particles_000000.png", "particles_000100.png", "particles_000200.png", "particles_moments.png",
                           "error.png"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
}

TEST_F(LocalizeCommand, GlobalStartConvergesAndReportsTheDistance)
{
  // 160 frames (60 m): enough to converge, and under 30 s with the other tests beside it.
  const std::string mapping = simulate("drive1", 1, 160);
  const std::string localized = simulate("drive2", 2, 160);
  const std::string model = (dir_ / "lidar.forest").string();
  ASSERT_EQ(runTool("train " + mapping + " --trees 5 -o " + model).exit_code, 0);
  const std::string map = (dir_ / "map").string();
  ASSERT_EQ(runTool("map " + mapping + " -m " + model + " --true-poses -o " + map).exit_code, 0);
  const auto run = runTool("localize " + localized + " --map " + map + " -m " + model +
                           " --global --particles 3000 --alpha-slow 0.001 -o " + (dir_ / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(dir_ / "out" / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["start"], "global");
  // Seen at commit time: converged after 10.5 m of 59 m, final error 0.68 m.
  ASSERT_TRUE(report["converged_after_m"].is_number()) << report.dump(2);
  EXPECT_GT(report["converged_after_m"].get<double>(), 0.0); // the first frames are lost
  EXPECT_LT(report["converged_after_m"].get<double>(), 30.0);
  EXPECT_LT(report["final_position_error_m"].get<double>(), 1.0);
  EXPECT_TRUE(report["recovered_after_m"].is_null());
}

TEST_F(LocalizeCommand, ObjectsOfTheFramesAreWeighedAgainstTheMapsObjectLayer)
{
  // 160 frames (60 m) of the campus loop with objects: past the stones, bush and bench of the
  // south side and the bush, tree and stone of the east side.
  const std::string world = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop_objects.yaml";
  const std::string mapping = simulate("drive1", 1, 160, world);
  const std::string localized = simulate("drive2", 2, 160, world);
  const std::string terrain = (dir_ / "lidar.forest").string(), objects = (dir_ / "objects.forest").string();
  ASSERT_EQ(runTool("train " + mapping + " --trees 5 -o " + terrain).exit_code, 0);
  ASSERT_EQ(runTool("train " + mapping + " --objects --classes bench,bush,stone,tree --bins 6 --trees 10 -o " + objects).exit_code, 0);
  const std::string map = (dir_ / "map").string();
  ASSERT_EQ(runTool("map " + mapping + " -m " + terrain + " --object-model " + objects + " --true-poses -o " + map).exit_code, 0);

  const fs::path out = dir_ / "localized";
  const auto run = runTool("localize " + localized + " --map " + map + " -m " + terrain + " --object-model " + objects +
                           " --object-share 0.3 -o " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["object_model"], objects);
  EXPECT_DOUBLE_EQ(report["object_share"].get<double>(), 0.3);
  // Seen at commit time: 175 objects in 158 frames, 18 object cells in 11 frames (an object's
  // cells are those whose centre its footprint holds, as in the map's layer; most clusters are a
  // thin visible side), mean error 0.21 m against odometry's 0.76 m, worst 0.82 m, every frame
  // in its true segment. The first two frames stand before the map's first cell and are skipped.
  EXPECT_EQ(report["failed"], 2);
  EXPECT_GT(report["objects"].get<int>(), 100);
  EXPECT_GT(report["object_cells"].get<int>(), 5);
  EXPECT_GT(report["frames_with_object_cells"].get<int>(), 3);
  EXPECT_LE(report["frames_with_object_cells"].get<int>(), report["object_cells"].get<int>());
  EXPECT_TRUE(report["success"].get<bool>());
  EXPECT_LT(report["mean_position_error_m"].get<double>(), 0.4);
  EXPECT_GT(report["odometry"]["mean_position_error_m"].get<double>(), 0.6);
  EXPECT_LT(report["max_position_error_m"].get<double>(), 1.1);

  // The CSV's per-frame counts add up to the report's.
  const std::vector<std::string> lines = csvLines(out / "frames.csv");
  ASSERT_EQ(lines.size(), 159u);
  const std::vector<std::string> header = csvFields(lines[0]);
  ASSERT_EQ(header[35], "objects");
  ASSERT_EQ(header[36], "object_cells");
  int objects_sum = 0, object_cells_sum = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = csvFields(lines[i]);
    objects_sum += std::stoi(fields[35]);
    object_cells_sum += std::stoi(fields[36]);
  }
  EXPECT_EQ(objects_sum, report["objects"].get<int>());
  EXPECT_EQ(object_cells_sum, report["object_cells"].get<int>());
}

TEST_F(LocalizeCommand, AnObjectModelOfOtherClassesOrWithoutAnObjectLayerIsRefused)
{
  smallDriveAndModel();
  // An object model of two classes; the small drive of the campus loop passes a stone and a bush.
  const std::string objects = (dir_ / "objects.forest").string();
  const std::string world = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop_objects.yaml";
  const std::string park = simulate("park", 1, 120, world);
  ASSERT_EQ(runTool("train " + park + " --objects --classes bush,stone --bins 6 --trees 3 -o " + objects).exit_code, 0);
  const auto no_layer = localizeSmall(writeMap("map", {"asphalt", "cobblestones"}, true), "--object-model " + objects);
  EXPECT_EQ(no_layer.exit_code, 1);
  EXPECT_NE(no_layer.output.find("[pcl_terrain::MonteCarloLocalization] the map has no object layer; expected one for "
                                 "observations of the object classes (bush, stone), from a map built with objects (§6.6)"),
            npos)
      << no_layer.output;

  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "cobblestones"};
  parameters.object_class_names = {"bench", "car", "stone"};
  pcl_terrain::TerrainMap map(parameters, pcl_terrain::TerrainMap::Position(-5.0, -5.0), pcl_terrain::TerrainMap::Size(175, 50));
  for (int cell = 0; cell < map.cellCount(); ++cell)
    map.observations()[cell] = 1;
  const std::string object_map = (dir_ / "object_map").string();
  pcl_terrain::io::saveTerrainMap(map, object_map);
  const auto other = localizeSmall(object_map, "--object-model " + objects);
  EXPECT_EQ(other.exit_code, 1);
  EXPECT_NE(other.output.find("[pcl_terrain::MonteCarloLocalization] the map's object classes (bench, car, stone) differ "
                              "from the observations' (bush, stone); expected a map built with the same model"),
            npos)
      << other.output;

  const auto terrain_model = localizeSmall(object_map, "--object-model " + small_model_);
  EXPECT_EQ(terrain_model.exit_code, 1);
  // A terrain model trained on a drive without -f: the recommended LiDAR set.
  EXPECT_NE(terrain_model.output.find(small_model_ + ": feature set 'lidar_context_wide'; expected an object model (train --objects)"),
            npos)
      << terrain_model.output;
  EXPECT_EQ(localizeSmall(object_map, "--object-model " + objects + " --object-share 1.5").exit_code, 2);
}

TEST_F(LocalizeCommand, AMapOfOtherClassesThanTheModelIsRefused)
{
  smallDriveAndModel();
  const auto run = localizeSmall(writeMap("grass_map", {"asphalt", "grass"}, true));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("grass_map/map.yaml:7: the map's classes (asphalt grass) differ from the model's (asphalt "
                            "cobblestones); expected the same classes in the same order"),
            npos)
      << run.output;
}

TEST_F(LocalizeCommand, AnEmptyMapIsRefused)
{
  smallDriveAndModel();
  const auto run = localizeSmall(writeMap("empty_map", {"asphalt", "cobblestones"}, false));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("terrain data"), npos) << run.output;
}

TEST_F(LocalizeCommand, AnInitialPoseOffTheMapIsRefused)
{
  smallDriveAndModel();
  const auto run = localizeSmall(writeMap("map", {"asphalt", "cobblestones"}, true), "--init 500,500,0");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("[pcl_terrain::MonteCarloLocalization::initializeAround] pose = (500 500   0); expected a "
                            "finite position on the map [-5 -5] - [30  5]"),
            npos)
      << run.output;
  EXPECT_EQ(localizeSmall(writeMap("map2", {"asphalt", "cobblestones"}, true), "--init 1,2").exit_code, 2);
  EXPECT_EQ(localizeSmall(writeMap("map3", {"asphalt", "cobblestones"}, true), "--init 1,2,0 --global").exit_code, 2);
}

TEST_F(LocalizeCommand, ADriveWithNanOdometryIsRefusedNamingTheLine)
{
  smallDriveAndModel();
  // odom_x (column 10) of frame 7, line 9 of frames.csv, becomes nan.
  const fs::path table = fs::path(small_drive_) / "frames.csv";
  std::vector<std::string> lines = csvLines(table);
  std::vector<std::string> fields = csvFields(lines[8]);
  ASSERT_EQ(fields[0], "7");
  fields[9] = "nan";
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string row;
    for (const std::string& field : i == 8 ? fields : csvFields(lines[i]))
      row += (row.empty() ? "" : ",") + field;
    text += row + "\n";
  }
  std::ofstream(table) << text;
  const auto run = localizeSmall(writeMap("map", {"asphalt", "cobblestones"}, true));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("small/frames.csv:9: field 10 'nan' is not finite; expected a finite stamp, pose and odometry"), npos)
      << run.output;
}

TEST_F(LocalizeCommand, KidnappingBeyondTheDriveOrBeforeTwentyMetresIsRefused)
{
  smallDriveAndModel();
  const std::string map = writeMap("map", {"asphalt", "cobblestones"}, true);
  const auto beyond = localizeSmall(map, "--kidnap-at 40");
  EXPECT_EQ(beyond.exit_code, 1);
  EXPECT_NE(beyond.output.find("--kidnap-at 40: the drive " + small_drive_ + " has 40 frames; expected a frame in [0, 40)"), npos)
      << beyond.output;
  // 40 frames at 3 m/s and 8 Hz are 15 m: there is no belief 20 m back to carry it to.
  const auto early = localizeSmall(map, "--kidnap-at 30");
  EXPECT_EQ(early.exit_code, 1) << early.output;
  EXPECT_NE(early.output.find("[pcl_terrain::LocalizationRun] kidnap_at = 30: driven 10.875 m by then"), npos) << early.output;
  EXPECT_NE(early.output.find("m by then; expected at least kidnap_distance_m = 20 m"), npos) << early.output;
}

TEST_F(LocalizeCommand, MissingMapFilesAndInputsAreNamed)
{
  smallDriveAndModel();
  const std::string map = writeMap("map", {"asphalt", "cobblestones"}, true);
  fs::remove(fs::path(map) / "terrain.tif");
  const auto missing = localizeSmall(map);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("terrain.tif"), npos) << missing.output;
  const auto not_a_map = localizeSmall(dir_.string());
  EXPECT_EQ(not_a_map.exit_code, 1);
  EXPECT_NE(not_a_map.output.find("map.yaml"), npos) << not_a_map.output;
  const auto not_a_drive = runTool("localize " + map + " --map " + map + " -m " + small_model_ + " -o " + (dir_ / "o").string());
  EXPECT_EQ(not_a_drive.exit_code, 1);
  EXPECT_NE(not_a_drive.output.find("expected one drive directory"), npos) << not_a_drive.output;
  const auto no_output = runTool("localize " + small_drive_ + " --map " + map + " -m " + small_model_);
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
}

} // namespace
