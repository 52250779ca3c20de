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
