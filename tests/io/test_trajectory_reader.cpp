// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>

#include "../common/error_message.h"
#include "../common/scratch_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace pcl_terrain;
using pcl_terrain_test::errorMessage;

namespace {

TEST(ReadTrajectory, FileWithABadLineNamesIt)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const std::string path = scratch.file("trajectory.csv");
  std::ofstream(path) << "# x, y\n0,0\n1 1\n2;2\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readTrajectory(path, false); }).find(path + ":4: '2;2' is not 'x,y'"),
            std::string::npos);
  std::ofstream(path) << "0,0\n3,4 # comment\n";
  EXPECT_DOUBLE_EQ(io::readTrajectory(path, false).length(), 5.0);
  EXPECT_DOUBLE_EQ(io::readTrajectory(path, true).length(), 10.0); // closed: back to the first waypoint
}

TEST(ReadTrajectory, MissingFileOrFolderIsAnIoError)
{
  EXPECT_NE(errorMessage<IoError>([] { io::readTrajectory("/nonexistent.csv", false); }).find("/nonexistent.csv"),
            std::string::npos);
  EXPECT_THROW(io::readTrajectory(std::filesystem::temp_directory_path().string(), false), IoError);
}

TEST(ReadTrajectory, OneWaypointOrARepeatedOneIsRefused)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const std::string path = scratch.file("trajectory.csv");
  std::ofstream(path) << "1,1\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readTrajectory(path, false); }).find("1 waypoints; expected at least 2"),
            std::string::npos);
  std::ofstream(path) << "1,1\n1,1\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readTrajectory(path, false); }).find("coincide"), std::string::npos);
}

} // namespace
