// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Integration: the built `pcl_terrain record` and `pcl_terrain replay`, run as a user would.
#include <pcl_terrain/grabber/fx6_codec.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct ToolRun {
  int exit_code{-1};
  std::string out;
  std::string err;
};

std::string
slurp(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ToolRun
runTool(const std::string& arguments, const fs::path& scratch)
{
  const fs::path out = scratch / "stdout.txt";
  const fs::path err = scratch / "stderr.txt";
  const std::string command = std::string("'") + PCL_TERRAIN_TOOL + "' " + arguments + " >'" +
                              out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  ToolRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

class Fx6Tool : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    if (std::string(PCL_TERRAIN_TOOL).empty())
      GTEST_SKIP() << "the pcl_terrain tool is not built";
    scratch_ = fs::temp_directory_path() / ("pcl_terrain_tool_fx6_" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }

  void
  TearDown() override
  {
    if (!scratch_.empty())
      fs::remove_all(scratch_);
  }

  fs::path scratch_;
};

} // namespace

TEST_F(Fx6Tool, RecordsTheSimulatorAndReplaysItIntoOrganizedPcds)
{
  const fs::path recording = scratch_ / "rec";
  const fs::path pcds = scratch_ / "pcds";
  const ToolRun record =
      runTool("record --source sim:boxes --duration 1 -o '" + recording.string() + "'", scratch_);
  ASSERT_EQ(record.exit_code, 0) << record.out << record.err;
  EXPECT_NE(record.out.find("recorded "), std::string::npos) << record.out;
  EXPECT_NE(record.out.find("Hz measured), 0 dropped, 0 corrupt"), std::string::npos) << record.out;
  EXPECT_TRUE(fs::exists(recording / "stream.fx6raw"));
  EXPECT_TRUE(fs::exists(recording / "recording.yaml"));

  const ToolRun replay = runTool("replay '" + recording.string() + "' -o '" + pcds.string() + "'",
                             scratch_);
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
  const std::string index = slurp(pcds / "index.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(index.begin(), index.end(), '\n')), frames + 1);
  EXPECT_NE(replay.out.find("replayed " + std::to_string(frames) + " frames"), std::string::npos)
      << replay.out;
}

TEST_F(Fx6Tool, RecordsTheSimulatorDrivingThroughAWorldFile)
{
  // The live path without hardware: the simulated FX6 on a world file, along its trajectory.
  const fs::path recording = scratch_ / "world";
  const fs::path pcds = scratch_ / "world_pcds";
  const std::string world = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/two_patches.yaml";
  const ToolRun record = runTool("record --source 'sim:" + world + "' --duration 1 -o '" + recording.string() + "'", scratch_);
  ASSERT_EQ(record.exit_code, 0) << record.out << record.err;
  const ToolRun replay = runTool("replay '" + recording.string() + "' -o '" + pcds.string() + "'", scratch_);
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

  const ToolRun missing = runTool("record --source sim:" + (scratch_ / "none.yaml").string() + " --duration 1 -o '" +
                                      (scratch_ / "x").string() + "'",
                                  scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE((missing.out + missing.err).find("none.yaml"), std::string::npos) << missing.err;
}

TEST_F(Fx6Tool, ATruncatedRecordingExitsWithTheOffset)
{
  const fs::path recording = scratch_ / "rec";
  ASSERT_EQ(runTool("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'",
                    scratch_)
                .exit_code,
            0);
  const fs::path stream = recording / "stream.fx6raw";
  fs::resize_file(stream, fs::file_size(stream) - 7);
  const ToolRun replay = runTool("replay '" + recording.string() + "' -o '" +
                                 (scratch_ / "pcds").string() + "'",
                             scratch_);
  EXPECT_EQ(replay.exit_code, 1);
  EXPECT_NE(replay.err.find("stream.fx6raw: chunk at byte offset "), std::string::npos)
      << replay.err;
  EXPECT_TRUE(fs::exists(scratch_ / "pcds" / "index.csv")) << "frames before the damage kept";
}

TEST_F(Fx6Tool, ARecordingThatYieldsFewerFramesThanItSaysExitsWithOne)
{
  const fs::path recording = scratch_ / "rec";
  ASSERT_EQ(runTool("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'", scratch_).exit_code, 0);
  std::string info = slurp(recording / "recording.yaml");
  const std::size_t at = info.find("\nframes: ");
  ASSERT_NE(at, std::string::npos) << info;
  info.replace(at, info.find('\n', at + 1) - at, "\nframes: 1000");
  std::ofstream(recording / "recording.yaml") << info;
  const ToolRun fewer = runTool("replay '" + recording.string() + "' -o '" + (scratch_ / "a").string() + "'", scratch_);
  EXPECT_EQ(fewer.exit_code, 1);
  EXPECT_NE(fewer.err.find("recording.yaml says 1000; expected at least one frame and no fewer than recorded"),
            std::string::npos)
      << fewer.err;

  // A stream of its header alone: no frames at all.
  fs::resize_file(recording / "stream.fx6raw", 16);
  const ToolRun none = runTool("replay '" + recording.string() + "' -o '" + (scratch_ / "b").string() + "'", scratch_);
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find(": replayed 0 frames but recording.yaml says 1000"), std::string::npos) << none.err;
}

TEST_F(Fx6Tool, ANanMirrorAngleOrAFolderAsRecordingYamlExitsWithOne)
{
  const fs::path recording = scratch_ / "rec";
  ASSERT_EQ(runTool("record --source sim:flat --duration 0.5 -o '" + recording.string() + "'", scratch_).exit_code, 0);
  const std::string info = slurp(recording / "recording.yaml");
  std::string nan_alpha = info;
  const std::size_t at = nan_alpha.find("alpha_deg: ");
  nan_alpha.replace(at, nan_alpha.find('\n', at) - at, "alpha_deg: .nan");
  std::ofstream(recording / "recording.yaml") << nan_alpha;
  const ToolRun nan = runTool("replay '" + recording.string() + "' -o '" + (scratch_ / "a").string() + "'", scratch_);
  EXPECT_EQ(nan.exit_code, 1);
  EXPECT_NE(nan.err.find("alpha_deg = nan; expected a finite angle"), std::string::npos) << nan.err;

  fs::remove(recording / "recording.yaml");
  fs::create_directory(recording / "recording.yaml");
  const ToolRun folder = runTool("replay '" + recording.string() + "' -o '" + (scratch_ / "b").string() + "'", scratch_);
  EXPECT_EQ(folder.exit_code, 1);
  EXPECT_NE(folder.err.find("recording.yaml: cannot read the recording description: is a directory; expected a "
                            "regular file"),
            std::string::npos)
      << folder.err;
}

TEST_F(Fx6Tool, BadSourcesAndUsageAreReported)
{
  const ToolRun bad_source = runTool("record --source tcp:robot -o '" + (scratch_ / "r").string() + "'",
                                 scratch_);
  EXPECT_EQ(bad_source.exit_code, 1);
  EXPECT_NE(bad_source.err.find("expected serial:DEVICE"), std::string::npos) << bad_source.err;
  const ToolRun missing = runTool("record --source serial:/dev/ttyFX6-none --duration 1 -o '" +
                                  (scratch_ / "s").string() + "'",
                              scratch_);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no such device"), std::string::npos) << missing.err;
  EXPECT_EQ(runTool("record --source sim --rate 12 -o x", scratch_).exit_code, 2);
  const ToolRun help = runTool("record --help", scratch_);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("Examples:"), std::string::npos);
}
