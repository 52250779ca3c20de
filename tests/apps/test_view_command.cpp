// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain view` run as a user would, without a display: its PNGs and videos checked by pixel.

#include "run_tool.h"
#include "scratch_directory.h"

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::test::ToolResult;
using pcl_terrain::test::runTool;

const std::string samples = PCL_TERRAIN_SAMPLES_DIR;
const std::string sample_frame = samples + "/data/fx6_campus_frame.pcd";
const std::string sample_drive = samples + "/drives/campus_default";

class ViewCommand : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  void
  SetUp() override
  {
    ::unsetenv("DISPLAY"); // the tool must start its own Xvfb
  }
};

TEST_F(ViewCommand, TopDownViewOfTheSampleFrameShowsEachObstacleCellRedAboveIt)
{
  const fs::path png = dir_ / "top.png";
  const ToolResult result = runTool("view " + sample_frame + " --what grid --viewpoint top -o " + png.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 960);
  ASSERT_EQ(image.rows, 720);

  // The same frame through the same default pipeline; the default view is orthographic, centred
  // 4 m ahead of the sensor's footprint, 5 m half height: 72 pixels per metre, forward up, left left.
  pcl_terrain::LidarGridPipeline pipeline;
  const pcl_terrain::LidarGridFrame frame = pipeline.process(pcl_terrain::io::readCloud(sample_frame).cloud);
  const pcl_terrain::Rgb red = pcl_terrain::classColour("obstacle", 5);
  int checked = 0;
  for (int cell = 0; cell < frame.grid.size(); ++cell) {
    if (!frame.grid.isObstacle(cell))
      continue;
    const Eigen::Vector3f centre = frame.grid.cellCentre(cell);
    const int u = static_cast<int>(480.0f - centre.y() * 72.0f);
    const int v = static_cast<int>(360.0f - (centre.x() - 4.0f) * 72.0f);
    if (v < 160) // under the title and legend
      continue;
    const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
    EXPECT_NEAR(p[2], red[0], 6) << "cell " << cell << " at (" << u << ", " << v << ")";
    EXPECT_NEAR(p[1], red[1], 6) << "cell " << cell;
    EXPECT_NEAR(p[0], red[2], 6) << "cell " << cell;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST_F(ViewCommand, WritesAPngPerRenderedFrameOfADriveAndAVideoOfThem)
{
  const fs::path video = dir_ / "drive.avi";
  const ToolResult result = runTool("view " + sample_drive + " --every 20 --viewpoint follow -o " + (dir_ / "views").string() +
                                    " --video " + video.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* stem : {"campus_default_000000", "campus_default_000020", "campus_default_000040"})
    EXPECT_TRUE(fs::exists(dir_ / "views" / (std::string(stem) + ".png"))) << stem;
  EXPECT_FALSE(fs::exists(dir_ / "views" / "campus_default_000010.png"));
  cv::VideoCapture capture(video.string());
  ASSERT_TRUE(capture.isOpened());
  int frames = 0;
  for (cv::Mat image; capture.read(image); ++frames) {
    EXPECT_EQ(image.cols, 960);
    EXPECT_EQ(image.rows, 720);
  }
  EXPECT_EQ(frames, 3);
}

TEST_F(ViewCommand, FailsNamingXvfbRunWithoutDisplayAndWithoutXvfb)
{
  const std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1); // no Xvfb to be found
  const ToolResult result = runTool("view " + sample_frame + " -o " + (dir_ / "view.png").string());
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("no X display (DISPLAY is not set)"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("`xvfb-run -a`"), std::string::npos) << result.output;
  EXPECT_FALSE(fs::exists(dir_ / "view.png"));
}

TEST_F(ViewCommand, AMapDirectoryIsShownWholeNorthUpWithEachCellInItsMostProbableClass)
{
  const fs::path map_dir = dir_ / "map", png = dir_ / "map.png";
  ToolResult result = runTool("map " + sample_drive + " -m " + samples + "/models/campus_lidar.forest --spatial -c " + samples +
                              "/config/fx6_dataset2.yaml -o " + map_dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = runTool("view " + map_dir.string() + " --viewpoint top -o " + png.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(image.cols, 960);
  ASSERT_EQ(image.rows, 720);

  // The robot stands at the map's centre facing north, nothing looked ahead: world (x, y) lands at
  // u = W/2 + (x − cx)·k, v = H/2 − (y − cy)·k, with k = H / (2 · 0.55 · max(Ly, Lx · H/W)).
  const pcl_terrain::TerrainMap map = pcl_terrain::io::loadTerrainMap(map_dir.string());
  const Eigen::Vector2d length = map.length().matrix(), centre = map.origin() + 0.5 * length;
  const double k = 720.0 / (2.0 * 0.55 * std::max(length.y(), length.x() * 720.0 / 960.0));
  const auto names = map.parameters().class_names;
  int checked = 0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    // Cells amid eight of the same class and height below τ: flat enough to show the exact colour.
    const int c = map.mostProbableClass(it.linearIndex());
    bool uniform = c != pcl_terrain::no_class;
    for (int dy = -1; dy <= 1 && uniform; ++dy)
      for (int dx = -1; dx <= 1 && uniform; ++dx) {
        const pcl_terrain::TerrainMap::Index n = *it + pcl_terrain::TerrainMap::Index(dx, dy);
        uniform = map.isValid(n) && map.mostProbableClass(map.linearIndex(n)) == c &&
                  std::abs(map.heights()(map.linearIndex(n))) < 0.05f;
      }
    if (!uniform)
      continue;
    const Eigen::Vector2d p = map.position(*it);
    const int u = static_cast<int>(480.0 + (p.x() - centre.x()) * k), v = static_cast<int>(360.0 - (p.y() - centre.y()) * k);
    const cv::Vec3b bgr = image.at<cv::Vec3b>(v, u);
    const pcl_terrain::Rgb expected = pcl_terrain::classColour(names[static_cast<std::size_t>(c)], c);
    EXPECT_NEAR(bgr[2], expected[0], 8) << "cell (" << it->x() << ", " << it->y() << ") at (" << u << ", " << v << ")";
    EXPECT_NEAR(bgr[1], expected[1], 8);
    EXPECT_NEAR(bgr[0], expected[2], 8);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST_F(ViewCommand, RefusesAMapOfCloudsOnePngForManyFramesAndAnUnknownVideoFormat)
{
  ToolResult result = runTool("view " + sample_frame + " --what map -o " + dir_.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("--what map needs drive or map directories; " + sample_frame +
                               " is neither (no drive.yaml or map.yaml)"),
            std::string::npos)
      << result.output;

  result = runTool("view " + sample_drive + " --what grid -o " + (dir_ / "one.png").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("names one PNG for 43 frames; give a folder instead"), std::string::npos)
      << result.output;

  result = runTool("view " + sample_frame + " -o " + dir_.string() + " --video " + (dir_ / "v.mkv").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("expected a .avi (Motion JPEG) or .mp4 (MPEG-4) file"), std::string::npos)
      << result.output;

  result = runTool("view " + sample_frame + " --viewpoint side -o " + dir_.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("--viewpoint"), std::string::npos) << result.output;
}

} // namespace
