// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain simulate` as a user runs it: repeatable drives, and bad worlds refused before writing.
#include "file_text.h"
#include "run_tool.h"
#include "sample_worlds.h"
#include "scratch_directory.h"

#include <pcl_terrain/io/drive.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;
using SimulateCommand = pcl_terrain_test::ScratchDirectoryTest;

using pcl_terrain_test::worlds_dir;

/** Every regular file under `dir` by relative path, with its bytes. */
std::map<std::string, std::string>
treeBytes(const fs::path& dir)
{
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = pcl_terrain_test::fileText(entry.path());
  return files;
}

TEST_F(SimulateCommand, TwoRunsWithTheSameSeedAreByteIdentical)
{
  const auto simulate = [&](const std::string& name, int seed) {
    return runTool("simulate " + worlds_dir + "campus_loop.yaml --frames 3 --seed " + std::to_string(seed) +
                   " --setting dusk -o " + path(name))
        .exit_code;
  };
  ASSERT_EQ(simulate("a", 5), 0);
  ASSERT_EQ(simulate("b", 5), 0);
  ASSERT_EQ(simulate("c", 6), 0);
  const auto files_a = treeBytes(dir_ / "a"), files_b = treeBytes(dir_ / "b"), files_c = treeBytes(dir_ / "c");
  EXPECT_EQ(files_a.size(), 8u + 3u * 3u); // 8 drive files with elevation_map.png + .yaml
  EXPECT_TRUE(files_a == files_b);
  EXPECT_NE(files_a.at("frames/000001.pcd"), files_c.at("frames/000001.pcd"));
  const pcl_terrain::io::Drive drive = pcl_terrain::io::readDrive(path("a"));
  EXPECT_EQ(drive.frames.size(), 3u);
  EXPECT_EQ(drive.info.setting, "dusk");
  EXPECT_EQ(drive.info.calibration.lidar_columns, 29);
}

TEST_F(SimulateCommand, GroundPhotosOverridesReplaceTheBlockAndAreRecordedInTheDrive)
{
  // A grey 2 x 2 PNG (sRGB 120); the world's root does not exist, --ground-photos replaces it.
  write("photos/flat/0.png", std::string("\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02\x00\x00\x00\x02\x08\x02\x00\x00\x00\xfd\xd4\x9a\x73\x00\x00\x00\x0e\x49\x44\x41\x54\x78\x9c\x63\xa8\x00\x03\x06\x08\x05\x00\x27\x6e\x05\xa1\xf3\x71\x8d\x71\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82", 71));
  const std::string world = write("w.yaml", "default_class: asphalt\nregions: []\n"
                                            "ground_photos: {root: nowhere, classes: {asphalt: [flat]}}\n"
                                            "trajectory: {waypoints: [[0, 0], [5, 0]]}\n");
  const auto run = runTool("simulate " + world + " --frames 1 --ground-photos " + path("photos") +
                           " --ground-photos-subset even -o " + path("out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(pcl_terrain_test::fileText(path("out/drive.yaml")).find("--ground-photos " + path("photos") + " --ground-photos-subset even"),
            std::string::npos);
  const auto without = runTool("simulate " + world + " --frames 1 -o " + path("out2"));
  EXPECT_EQ(without.exit_code, 1);
  EXPECT_NE(without.output.find(world + ":3: ground_photos.root '" + path("nowhere") + "' is not a folder"), std::string::npos)
      << without.output;
  const auto no_block = runTool("simulate " + std::string(worlds_dir) + "two_patches.yaml --frames 1 --ground-photos " +
                                path("photos") + " -o " + path("out3"));
  EXPECT_EQ(no_block.exit_code, 1);
  EXPECT_NE(no_block.output.find("given, but the world has no ground_photos block"), std::string::npos) << no_block.output;
}

TEST_F(SimulateCommand, BadWorldFileExitsWithOneAndNamesTheLine)
{
  const std::string world =
      write("bad.yaml", "default_class: asphalt\nregions:\n  - class: lava\n    rectangle: [0, 0, 1, 1]\n");
  const auto run = runTool("simulate " + world + " -o " + path("out"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find(world + ":3: unknown class 'lava'"), std::string::npos) << run.output;
}

TEST_F(SimulateCommand, AMapResolutionBeyondTheRasterBudgetExitsWithOneBeforeWriting)
{
  // A 2 km map at 1 cm: 4e10 cells, a 40 GB terrain map (issue 15: 1 km at 1 cm asked 10 GB).
  const std::string world = write("wide.yaml", "default_class: asphalt\nregions:\n  - {class: grass, rectangle: [0, 0, 4, 4]}\n"
                                               "trajectory:\n  waypoints: [[0, 2], [10, 2]]\nmap: {min: [0, 0], max: [2000, 2000]}\n");
  const auto run = runTool("simulate " + world + " --map-resolution 0.01 -o " + path("out"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("map resolution 0.01 m over the map of " + world +
                            ": a raster of 200000 x 200000 cells of 5 bytes needs 2e+11 bytes"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("bytes; the budget is 2147483648 bytes (shrink the extent or coarsen the resolution)"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "drive.yaml"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "frames"));
}

} // namespace
