// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Integration: the built `pcl_terrain record` and `pcl_terrain replay`, run as a user would.
#include <pcl_terrain/grabber/fx6_codec.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "file_text.h"
#include "run_tool.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using pcl_terrain::test::runToolApart;
using pcl_terrain_test::fileText;

class Fx6Tool : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  void
  SetUp() override
  {
    if (std::string(PCL_TERRAIN_TOOL).empty())
      GTEST_SKIP() << "the pcl_terrain tool is not built";
  }
};

} // namespace

TEST_F(Fx6Tool, RecordsTheSimulatorAndReplaysItIntoOrganizedPcds)
{
  const fs::path recording = dir_ / "rec";
  const fs::path pcds = dir_ / "pcds";
  const auto record =
      runToolApart("record --source sim:boxes --duration 1 -o '" + recording.string() + "'", dir_);
  ASSERT_EQ(record.exit_code, 0) << record.out << record.err;
  EXPECT_NE(record.out.find("recorded "), std::string::npos) << record.out;
  EXPECT_NE(record.out.find("Hz measured), 0 dropped, 0 corrupt"), std::string::npos) << record.out;
  EXPECT_TRUE(fs::exists(recording / "stream.fx6raw"));
  EXPECT_TRUE(fs::exists(recording / "recording.yaml"));

  const auto replay = runToolApart("replay '" + recording.string() + "' -o '" + pcds.string() + "'",
                             dir_);
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("replayed "), std::string::npos) << replay.out;

  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(pcds)) {
    if (entry.path().extension() != ".pcd")
      continue;
    ++frames;
    pcl::PointCloud<pcl::PointXYZI> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(entry.path().string(), cloud), 0) << entry.path();
    EXPECT_EQ(cloud.width, pcl_terrain::fx6::columns);
    EXPECT_EQ(cloud.height, pcl_terrain::fx6::rows);
  }
  // 1 s at 16 Hz, minus the start-up handshake.
  EXPECT_GE(frames, 8u);
  EXPECT_LE(frames, 18u);
  const std::string index = fileText(pcds / "index.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(index.begin(), index.end(), '\n')), frames + 1);
  EXPECT_NE(replay.out.find("replayed " + std::to_string(frames) + " frames"), std::string::npos)
      << replay.out;
}

TEST_F(Fx6Tool, RecordsTheSimulatorDrivingThroughAWorldFile)
{
  // The live path without hardware: the simulated FX6 on a world file, along its trajectory.
  const fs::path recording = dir_ / "world";
  const fs::path pcds = dir_ / "world_pcds";
  const std::string world = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/two_patches.yaml";
  const auto record = runToolApart("record --source 'sim:" + world + "' --duration 1 -o '" + recording.string() + "'", dir_);
  ASSERT_EQ(record.exit_code, 0) << record.out << record.err;
  const auto replay = runToolApart("replay '" + recording.string() + "' -o '" + pcds.string() + "'", dir_);
  ASSERT_EQ(replay.exit_code, 0) << replay.out << replay.err;
  std::size_t frames = 0, with_returns = 0;
  for (const auto& entry : fs::directory_iterator(pcds)) {
    if (entry.path().extension() != ".pcd")
      continue;
    ++frames;
    pcl::PointCloud<pcl::PointXYZI> cloud;
    ASSERT_EQ(pcl::io::loadPCDFile(entry.path().string(), cloud), 0) << entry.path();
    // Mounted 0.5 m above the world's ground: most beams that return hit it.
    const auto valid = std::count_if(cloud.begin(), cloud.end(), [](const pcl::PointXYZI& p) { return p.intensity > 0.0f; });
    with_returns += valid > 500;
  }
  EXPECT_GE(frames, 8u);
  EXPECT_EQ(with_returns, frames);

  const auto missing = runToolApart("record --source sim:" + (dir_ / "none.yaml").string() + " --duration 1 -o '" +
                                      (dir_ / "x").string() + "'",
                                  dir_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE((missing.out + missing.err).find("none.yaml"), std::string::npos) << missing.err;
}

TEST_F(Fx6Tool, ATruncatedRecordingExitsWithTheOffset)
{
  const fs::path recording = dir_ / "rec";
  ASSERT_EQ(runToolApart("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'",
                    dir_)
                .exit_code,
            0);
  const fs::path stream = recording / "stream.fx6raw";
  fs::resize_file(stream, fs::file_size(stream) - 7);
  const auto replay = runToolApart("replay '" + recording.string() + "' -o '" +
                                 (dir_ / "pcds").string() + "'",
                             dir_);
  EXPECT_EQ(replay.exit_code, 1);
  EXPECT_NE(replay.err.find("stream.fx6raw: chunk at byte offset "), std::string::npos)
      << replay.err;
  EXPECT_TRUE(fs::exists(dir_ / "pcds" / "index.csv")) << "frames before the damage kept";
}

TEST_F(Fx6Tool, ARecordingThatYieldsFewerFramesThanItSaysExitsWithOne)
{
  const fs::path recording = dir_ / "rec";
  ASSERT_EQ(runToolApart("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'", dir_).exit_code, 0);
  std::string info = fileText(recording / "recording.yaml");
  const std::size_t at = info.find("\nframes: ");
  ASSERT_NE(at, std::string::npos) << info;
  info.replace(at, info.find('\n', at + 1) - at, "\nframes: 1000");
  std::ofstream(recording / "recording.yaml") << info;
  const auto fewer = runToolApart("replay '" + recording.string() + "' -o '" + (dir_ / "a").string() + "'", dir_);
  EXPECT_EQ(fewer.exit_code, 1);
  EXPECT_NE(fewer.err.find("recording.yaml says 1000; expected at least one frame and no fewer than recorded"),
            std::string::npos)
      << fewer.err;

  // A stream of its header alone: no frames at all.
  fs::resize_file(recording / "stream.fx6raw", 16);
  const auto none = runToolApart("replay '" + recording.string() + "' -o '" + (dir_ / "b").string() + "'", dir_);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find(": replayed 0 frames but recording.yaml says 1000"), std::string::npos) << none.err;
}

TEST_F(Fx6Tool, ANanMirrorAngleOrAFolderAsRecordingYamlExitsWithOne)
{
  const fs::path recording = dir_ / "rec";
  ASSERT_EQ(runToolApart("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'", dir_).exit_code, 0);
  const std::string info = fileText(recording / "recording.yaml");
  std::string nan_alpha = info;
  const std::size_t at = nan_alpha.find("alpha_deg: ");
  nan_alpha.replace(at, nan_alpha.find('\n', at) - at, "alpha_deg: .nan");
  std::ofstream(recording / "recording.yaml") << nan_alpha;
  const auto nan = runToolApart("replay '" + recording.string() + "' -o '" + (dir_ / "a").string() + "'", dir_);
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_NE(nan.err.find("alpha_deg = nan; expected a finite angle"), std::string::npos) << nan.err;

  fs::remove(recording / "recording.yaml");
  fs::create_directory(recording / "recording.yaml");
  const auto folder = runToolApart("replay '" + recording.string() + "' -o '" + (dir_ / "b").string() + "'", dir_);
  EXPECT_EQ(folder.exit_code, 1);
  EXPECT_NE(folder.err.find("recording.yaml: cannot read the recording description: is a directory; expected a "
                            "regular file"),
            std::string::npos)
      << folder.err;
}

TEST_F(Fx6Tool, BadSourcesAndUsageAreReported)
{
  const auto bad_source = runToolApart("record --source tcp:robot -o '" + (dir_ / "r").string() + "'",
                                 dir_);
  EXPECT_EQ(bad_source.exit_code, 1);
  EXPECT_NE(bad_source.err.find("expected serial:DEVICE"), std::string::npos) << bad_source.err;
  const auto missing = runToolApart("record --source serial:/dev/ttyFX6-none --duration 1 -o '" +
                                  (dir_ / "s").string() + "'",
                              dir_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no such device"), std::string::npos) << missing.err;
  EXPECT_EQ(runToolApart("record --source sim --rate 12 -o x", dir_).exit_code, 2);
  const auto help = runToolApart("record --help", dir_);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Examples:"), std::string::npos);
}
