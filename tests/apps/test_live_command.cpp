// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain live` run as a user would: a soak on the simulated FX6 at 16 Hz, Ctrl-C mid-run, a
// recording that breaks off mid-stream, a full disk under the map, and bad options.
#include <pcl_terrain/io/map_io.h>

#include "file_text.h"
#include "run_tool.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;

class LiveCommand : public ::testing::Test {
protected:
  // One directory for the suite: the models and maps the tests share are made once per process.
  static void
  SetUpTestSuite()
  {
    scratch_ = std::make_unique<pcl_terrain_test::ScratchDirectory>();
    dir_ = scratch_->path();
  }
  static void
  TearDownTestSuite()
  {
    scratch_.reset();
  }
  /** The demo's bundled LiDAR model with its CRF (asphalt, cobblestones; samples/models/train.sh). */
  static std::string
  model()
  {
    return samples_ + "/models/campus_lidar.forest";
  }
  /** `live` on the campus loop with the model, plus `arguments`. */
  static std::string
  live(const std::string& arguments)
  {
    return "live --source sim:" + samples_ + "/worlds/campus_loop.yaml -m " + model() + " --spatial" + config_ + " " + arguments;
  }
  static nlohmann::json
  report(const fs::path& file)
  {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
  }
  static void
  expectEveryFrameAccountedFor(const nlohmann::json& frames)
  {
    EXPECT_EQ(frames["received"].get<std::uint64_t>(),
              frames["processed"].get<std::uint64_t>() + frames["dropped"].get<std::uint64_t>() +
                  frames["failed"].get<std::uint64_t>())
        << frames.dump();
  }

  /** An object model on the park's boxwood, car and stone, trained once (as test_object_commands does). */
  static std::string
  objectModel()
  {
    const fs::path model = dir_ / "objects.forest";
    if (!fs::exists(model)) {
      const std::string drive = (dir_ / "park").string();
      const auto simulated = runTool("simulate " + samples_ + "/worlds/object_park.yaml --seed 3 --no-camera --frames 160 -o " + drive);
      EXPECT_EQ(simulated.exit_code, 0) << simulated.output;
      const auto trained = runTool("train " + drive + " --objects --classes boxwood,car,stone --bins 6 --trees 10 -o " + model.string());
      EXPECT_EQ(trained.exit_code, 0) << trained.output;
    }
    return model.string();
  }
  /** A prior map of the campus loop's first metres, made once by `live` itself. */
  static fs::path
  priorMap()
  {
    const fs::path map = dir_ / "prior_map";
    if (!fs::exists(map)) {
      const auto mapped = runTool(live("--duration 6 --map-out " + map.string()));
      EXPECT_EQ(mapped.exit_code, 0) << mapped.output;
    }
    return map;
  }

  static inline std::unique_ptr<pcl_terrain_test::ScratchDirectory> scratch_;
  static inline fs::path dir_;
  static inline const std::string samples_ = PCL_TERRAIN_SAMPLES_DIR;
  static inline const std::string config_ = " -c " + std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/fx6_dataset2.yaml";
};

TEST_F(LiveCommand, SoakAt16HzAccountsForEveryFrameAndWritesMapViewsAndReport)
{
  // CI's soak: 12 s, so that the test stays under 25 s on a loaded machine (the 10-minute run by hand is in docs/reliability.md).
  const fs::path map = dir_ / "soak_map", views = dir_ / "soak_views", report_path = dir_ / "soak.json";
  const auto run = runTool(live("--rate 16 --duration 12 --map-out " + map.string() + " --view " + views.string() +
                                " --view-every 8 --report " + report_path.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // The status line once a second: 12 in 12 s, give or take the timing of a loaded machine.
  int status_lines = 0;
  for (auto at = run.output.find(" s: in "); at != std::string::npos; at = run.output.find(" s: in ", at + 1))
    ++status_lines;
  EXPECT_GE(status_lines, 9) << run.output;
  EXPECT_LE(status_lines, 14) << run.output;
  const nlohmann::json r = report(report_path);
  expectEveryFrameAccountedFor(r["frames"]);
  // 16 Hz for 12 s, less the start-up of the sensor handshake.
  EXPECT_GE(r["frames"]["received"].get<int>(), 16 * 10);
  EXPECT_LE(r["frames"]["received"].get<int>(), 16 * 13);
  EXPECT_EQ(r["frames"]["corrupt"], 0);
  EXPECT_GT(r["memory_kb"]["rss_start"].get<int>(), 0);
  EXPECT_GE(r["memory_kb"]["rss_peak"].get<int>(), r["memory_kb"]["rss_end"].get<int>());
  EXPECT_GT(r["stage_ms"]["total"]["median"].get<double>(), 0.0);
  EXPECT_GE(r["stage_ms"]["total"]["p99"].get<double>(), r["stage_ms"]["total"]["median"].get<double>());
  const int views_written = static_cast<int>(std::distance(fs::directory_iterator(views), fs::directory_iterator()));
  EXPECT_EQ(views_written, r["views"]["rendered"].get<int>());
  EXPECT_GT(views_written, 0);
  const pcl_terrain::TerrainMap loaded = pcl_terrain::io::loadTerrainMap(map.string(), {"asphalt", "cobblestones"});
  EXPECT_EQ(loaded.size().x(), r["map"]["size"][0].get<int>());
}

TEST_F(LiveCommand, SigintMidRunFinishesTheQueueAndWritesTheMapAndTheReport)
{
  const fs::path map = dir_ / "sigint_map", report_path = dir_ / "sigint.json";
  const std::string tool = PCL_TERRAIN_TOOL;
  const auto run = runTool("--version > /dev/null; " + tool + " " + live("--map-out " + map.string() + " --report " + report_path.string()) +
                           " & pid=$!; sleep 6; kill -INT $pid; wait $pid");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("live: stopped by signal 2; the queue was processed"), std::string::npos) << run.output;
  const nlohmann::json r = report(report_path);
  expectEveryFrameAccountedFor(r["frames"]);
  EXPECT_GT(r["frames"]["processed"].get<int>(), 16);
  EXPECT_TRUE(fs::is_regular_file(map / "map.yaml"));
  EXPECT_NO_THROW(pcl_terrain::io::loadTerrainMap(map.string(), {"asphalt", "cobblestones"}));
}

TEST_F(LiveCommand, ARecordingThatBreaksOffEndsWithAnErrorAfterSavingTheMapSoFar)
{
  const fs::path recording = dir_ / "recording", map = dir_ / "broken_map", report_path = dir_ / "broken.json";
  const auto record = runTool("record --source sim:" + samples_ + "/worlds/campus_loop.yaml --duration 2 -o " + recording.string());
  ASSERT_EQ(record.exit_code, 0) << record.output;
  // Cut the stream in the middle of a message, as an unplugged device leaves it.
  const fs::path stream = recording / "stream.fx6raw";
  fs::resize_file(stream, fs::file_size(stream) * 2 / 3 + 17);
  const auto run = runTool("live --source replay:" + recording.string() + " -m " + model() + config_ + " --map-out " +
                           map.string() + " --report " + report_path.string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("error: the stream ended: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the map and the report so far were written"), std::string::npos) << run.output;
  const nlohmann::json r = report(report_path);
  expectEveryFrameAccountedFor(r["frames"]);
  EXPECT_GT(r["frames"]["processed"].get<int>(), 5);
  EXPECT_FALSE(r["stream_error"].get<std::string>().empty());
  EXPECT_NO_THROW(pcl_terrain::io::loadTerrainMap(map.string(), {"asphalt", "cobblestones"}));
}

TEST_F(LiveCommand, AFullDiskLeavesTheMapOfThePreviousRunIntact)
{
  const fs::path map = dir_ / "full_disk_map";
  const auto first = runTool(live("--duration 2 --map-out " + map.string()));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string map_yaml = pcl_terrain_test::fileText(map / "map.yaml"), terrain = pcl_terrain_test::fileText(map / "terrain.tif");
  // RLIMIT_FSIZE of 4 KiB with SIGXFSZ ignored: writes beyond it fail with EFBIG, as on a full disk.
  const std::string tool = PCL_TERRAIN_TOOL;
  const auto full = runTool("--version > /dev/null; trap '' XFSZ; ulimit -f 4; " + tool + " " +
                            live("--duration 2 --map-out " + map.string()));
  EXPECT_EQ(full.exit_code, 1) << full.output;
  EXPECT_NE(full.output.find("error: "), std::string::npos) << full.output;
  EXPECT_EQ(pcl_terrain_test::fileText(map / "map.yaml"), map_yaml);
  EXPECT_EQ(pcl_terrain_test::fileText(map / "terrain.tif"), terrain);
  EXPECT_NO_THROW(pcl_terrain::io::loadTerrainMap(map.string(), {"asphalt", "cobblestones"}));
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".full_disk_map.tmp"), std::string::npos) << entry.path();
}

TEST_F(LiveCommand, ObjectModelPutsTheObjectsInTheMapTheViewsAndTheReport)
{
  const std::string objects = objectModel();
  const fs::path map = dir_ / "objects_map", views = dir_ / "objects_views", report_path = dir_ / "objects.json";
  const auto run = runTool("live --source sim:" + samples_ + "/worlds/object_park.yaml -m " + model() + config_ +
                           " --object-model " + objects + " --duration 5 --map-out " + map.string() + " --view " +
                           views.string() + " --view-every 16 --report " + report_path.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json r = report(report_path);
  expectEveryFrameAccountedFor(r["frames"]);
  EXPECT_GE(r["frames"]["processed"].get<int>(), 16 * 3);
  // The park's benches, shrubs, stones and cars stand beside the path from its first metres.
  const int found = r["objects"]["found"].get<int>();
  EXPECT_GT(found, 0) << r["objects"].dump();
  int by_class = 0;
  for (const std::string name : {"boxwood", "car", "stone"})
    by_class += r["objects"]["by_class"][name].get<int>();
  EXPECT_EQ(by_class, found) << r["objects"].dump();
  EXPECT_GT(r["stage_ms"]["objects"]["median"].get<double>(), 0.0);
  const pcl_terrain::TerrainMap loaded = pcl_terrain::io::loadTerrainMap(map.string(), {"asphalt", "cobblestones"});
  EXPECT_EQ(loaded.parameters().object_class_names, (std::vector<std::string>{"boxwood", "car", "stone"}));
  EXPECT_FALSE(loaded.objectProbabilities().array().isNaN().all()); // the cells under the objects
  EXPECT_GT(r["views"]["rendered"].get<int>(), 0);
}

TEST_F(LiveCommand, LocalizeOnAPriorMapTracksTheSimulatedRobotAndReportsEveryFrame)
{
  const fs::path prior = priorMap(), views = dir_ / "localize_views", report_path = dir_ / "localize.json";
  const auto run = runTool(live("--duration 6 --localize-on " + prior.string() + " --view " + views.string() +
                                " --view-every 16 --report " + report_path.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json r = report(report_path);
  expectEveryFrameAccountedFor(r["frames"]);
  const nlohmann::json& l = r["localization"];
  const int processed = r["frames"]["processed"].get<int>(), localized = l["localized"].get<int>();
  EXPECT_EQ(localized + l["failed"].get<int>(), processed) << l.dump();
  // The robot starts 0.4 m behind the map's first cells (the LiDAR looks ahead): those frames
  // are rejected as off the map, the rest tracked.
  EXPECT_GE(localized, processed - 16) << l["last_failure"];
  ASSERT_EQ(l["frames"].size(), static_cast<std::size_t>(localized));
  // The simulator knows the true pose: the estimate stays within a few cells of it on the 6 m driven.
  EXPECT_LT(l["error_m"]["mean"].get<double>(), 0.3) << l["error_m"].dump();
  EXPECT_LT(l["error_m"]["max"].get<double>(), 0.6) << l["error_m"].dump();
  for (const auto& frame : l["frames"]) {
    EXPECT_GE(frame["error_m"].get<double>(), 0.0);
    EXPECT_GT(frame["effective_sample_size"].get<double>(), 0.0);
  }
  EXPECT_GT(l["distance_m"].get<double>(), 3.0);
  EXPECT_GT(r["views"]["rendered"].get<int>(), 0);
}

TEST_F(LiveCommand, LocalizeOnABadMapExitsWithClearMessages)
{
  const fs::path other = dir_ / "other_classes_map";
  fs::copy(priorMap(), other, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::string yaml = pcl_terrain_test::fileText(other / "map.yaml");
  yaml.replace(yaml.find("cobblestones"), 12, "gravel");
  std::ofstream(other / "map.yaml") << yaml;
  const auto other_classes = runTool(live("--duration 1 --localize-on " + other.string()));
  EXPECT_EQ(other_classes.exit_code, 1);
  EXPECT_NE(other_classes.output.find("map.yaml:7: the map's classes (asphalt gravel) differ from the model's (asphalt "
                                      "cobblestones); expected the same classes in the same order"),
            std::string::npos)
      << other_classes.output;
  const auto missing = runTool(live("--duration 1 --localize-on " + (dir_ / "no_such_map").string()));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("--localize-on: Directory does not exist: " + (dir_ / "no_such_map").string()), std::string::npos)
      << missing.output;
  const fs::path empty = dir_ / "empty_map";
  fs::create_directories(empty);
  const auto no_yaml = runTool(live("--duration 1 --localize-on " + empty.string()));
  EXPECT_EQ(no_yaml.exit_code, 1);
  EXPECT_NE(no_yaml.output.find("empty_map/map.yaml: cannot open YAML file (No such file or directory)"), std::string::npos)
      << no_yaml.output;
  const auto no_robot = runTool("live --source sim -m " + model() + " --localize-on " + priorMap().string());
  EXPECT_EQ(no_robot.exit_code, 1);
  EXPECT_NE(no_robot.output.find("--localize-on needs odometry and the robot's start pose; source 'sim' has none "
                                 "(only sim:WORLD.yaml with a trajectory drives a robot here)"),
            std::string::npos)
      << no_robot.output;
  const auto terrain_as_objects = runTool(live("--duration 1 --object-model " + model()));
  EXPECT_EQ(terrain_as_objects.exit_code, 1);
  EXPECT_NE(terrain_as_objects.output.find(model() + ": feature set 'lidar'; expected an object model (train --objects)"),
            std::string::npos)
      << terrain_as_objects.output;
}

TEST_F(LiveCommand, BadOptionsExitWithClearMessages)
{
  const auto camera_without_images = runTool("live --source sim -m " + model() + " --camera-model " + model());
  EXPECT_EQ(camera_without_images.exit_code, 1);
  EXPECT_NE(camera_without_images.output.find("needs camera images; source 'sim' has none (only sim:WORLD.yaml simulates a camera here)"),
            std::string::npos)
      << camera_without_images.output;
  const auto bad_source = runTool("live --source tcp:1234 -m " + model());
  EXPECT_EQ(bad_source.exit_code, 1);
  EXPECT_NE(bad_source.output.find("source = 'tcp:1234'; expected serial:DEVICE"), std::string::npos) << bad_source.output;
  const auto no_model = runTool("live --source sim");
  EXPECT_EQ(no_model.exit_code, 2) << no_model.output;
  const auto bad_rate = runTool("live --source sim -m " + model() + " --rate 10");
  EXPECT_EQ(bad_rate.exit_code, 2) << bad_rate.output;
}

} // namespace
