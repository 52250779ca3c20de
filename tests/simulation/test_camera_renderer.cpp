// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <pinhole_camera.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/camera_renderer.h>
#include <pcl_terrain/simulation/lidar_simulator.h>
#include <pcl_terrain/simulation/robot.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

constexpr double pi = 3.14159265358979323846;

/** A pinhole camera without distortion. */
CameraModel
pinhole()
{
  return pcl_terrain_test::pinholeCamera(320, 240, 250.0);
}

/** The camera of the default rig on a robot at the origin looking east. */
Eigen::Isometry3d
cameraPose(double height_m, double pitch_deg)
{
  return SensorRig::cameraMounting(0.0, height_m, pitch_deg);
}

double
brightness(const cv::Mat& image, int row, int col)
{
  const cv::Vec3b p = image.at<cv::Vec3b>(row, col);
  return (p[0] + p[1] + p[2]) / 3.0;
}

TEST(CameraRenderer, PixelLabelsFollowTheGroundGeometry)
{
  // Asphalt for x < 3 m, grass beyond; camera 1 m high pitched 30° down: the centre column's
  // pixel v sees the ground at x = h / tan(30° + atan((v − cy) / f)).
  World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/two_patches.yaml");
  world.obstacles.clear();
  world.finalize();
  const CameraModel camera = pinhole();
  const CameraRenderer renderer(world, camera, Lighting::morning);
  const CameraImage frame = renderer.render(cameraPose(1.0, 30.0), 0.0, 1);
  const int col = static_cast<int>(camera.cx + 0.5);
  int checked = 0;
  for (int v = 0; v < camera.height; ++v) {
    const double angle = 30.0 * pi / 180.0 + std::atan((v - camera.cy) / camera.fy);
    const double x = angle > 0.0 ? 1.0 / std::tan(angle) : 1e9;
    if (std::abs(x - 3.0) < 0.05 || std::abs(x - 40.0) < 2.0 || std::abs(x - 60.0) < 3.0)
      continue; // border pixels: grass is x in [3, 40), asphalt around it, nothing beyond 60 m
    const int expected = x > 60.0 ? 255 : (x < 3.0 || x >= 40.0 ? 0 : 2);
    EXPECT_EQ(frame.labels.at<std::uint8_t>(v, col), expected) << "row " << v << ", ground x " << x;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(CameraRenderer, DeterministicAndDarkerAtNight)
{
  const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  const CameraModel camera = pinhole();
  Eigen::Isometry3d pose = cameraPose(0.7, 25.0);
  pose.translation() += Eigen::Vector3d(10.0, 0.0, 0.0);
  double mean[4];
  for (const Lighting lighting : {Lighting::morning, Lighting::midday, Lighting::dusk, Lighting::night}) {
    const CameraRenderer renderer(world, camera, lighting);
    const CameraImage a = renderer.render(pose, 0.0, 3), b = renderer.render(pose, 0.0, 3);
    EXPECT_EQ(cv::countNonZero(a.image.reshape(1) != b.image.reshape(1)), 0) << lightingName(lighting);
    mean[static_cast<int>(lighting)] = cv::mean(a.image)[0] + cv::mean(a.image)[1] + cv::mean(a.image)[2];
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(mean[3], 0.6 * mean[k]) << lightingName(static_cast<Lighting>(k));
  // Dusk darkens over the drive.
  const CameraRenderer dusk(world, camera, Lighting::dusk);
  EXPECT_LT(cv::mean(dusk.render(pose, 120.0, 3).image)[2], 0.8 * cv::mean(dusk.render(pose, 0.0, 3).image)[2]);
  EXPECT_NE(errorMessage<InvalidParameter>([] { parseLighting("noon"); }).find("setting = 'noon'"), std::string::npos);
}

TEST(CameraRenderer, ThreadsRenderTheSameImage)
{
  const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  Eigen::Isometry3d pose = cameraPose(0.7, 25.0);
  pose.translation() += Eigen::Vector3d(25.0, 19.0, 0.0);
  CameraRenderer renderer(world, pinhole(), Lighting::midday);
  const CameraImage one = renderer.render(pose, 0.0, 4);
  renderer.setThreads(3);
  EXPECT_EQ(renderer.getThreads(), 3u);
  const CameraImage three = renderer.render(pose, 0.0, 4);
  EXPECT_EQ(cv::countNonZero(one.image.reshape(1) != three.image.reshape(1)), 0);
  EXPECT_EQ(cv::countNonZero(one.labels != three.labels), 0);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { renderer.setThreads(0); }).find("threads = 0; expected >= 1"),
            std::string::npos);
}

TEST(CameraRenderer, RoofCastsAHardShadowAtMidday)
{
  // Flat asphalt, a roof over x in [2.5, 4] at 2.4 m: its ground is darker than the open ground
  // in front of it, clearly so under the midday sun.
  World world = World::flat(0);
  Obstacle roof;
  roof.object_class = "roof";
  roof.centre = {3.25f, 0.0f};
  roof.size = {1.5f, 20.0f};
  roof.z_min_m = 2.4f;
  roof.z_max_m = 2.6f;
  world.obstacles = {roof};
  world.finalize();
  const CameraModel camera = pinhole();
  auto rowOfGroundX = [&](double x) {
    const double angle = std::atan(1.0 / x) - 30.0 * pi / 180.0;
    return static_cast<int>(std::lround(camera.cy + camera.fy * std::tan(angle)));
  };
  // The sun (58° up, in the north-west: toward-sun (−0.375, 0.375, 0.848)) shadows the ground
  // 1.06 m east of the roof: on the centre column x ≈ 3.56 … 5.06 m. x = 3.8 m is shadowed and
  // under the roof, x = 1.5 m open.
  const int open_row = rowOfGroundX(1.5), shade_row = rowOfGroundX(3.8);
  const int col = static_cast<int>(camera.cx);
  auto band = [&](const cv::Mat& image, int row) {
    double sum = 0.0;
    for (int c = col - 20; c <= col + 20; ++c)
      sum += brightness(image, row, c);
    return sum / 41.0;
  };
  const cv::Mat midday = CameraRenderer(world, camera, Lighting::midday).render(cameraPose(1.0, 30.0), 0.0, 2).image;
  const cv::Mat morning = CameraRenderer(world, camera, Lighting::morning).render(cameraPose(1.0, 30.0), 0.0, 2).image;
  EXPECT_LT(band(midday, shade_row), 0.6 * band(midday, open_row));
  EXPECT_LT(band(morning, shade_row), band(morning, open_row));
  EXPECT_GT(band(morning, shade_row), 0.4 * band(morning, open_row)); // soft: only the sky view is lost
}

TEST(CalibrationScene, CheckerboardVisibleToCameraAndLidar)
{
  // One board of 8 × 8 squares (7 × 7 inner corners) 3.5 m ahead, low enough for the camera
  // pitched 25° down: OpenCV finds its corners in the rendered image, and the LiDAR's board points
  // lie in the board's plane x = 3.49 m.
  World world = World::flat(0);
  Obstacle board;
  board.object_class = "board";
  board.centre = {3.5f, 0.0f};
  board.size = {0.02f, 0.5f};
  board.z_min_m = 0.05f;
  board.z_max_m = 0.55f;
  board.reflectance = 0.5f;
  board.checkerboard_squares = 8;
  world.obstacles = {board};
  world.finalize();
  const SensorRig rig;
  CameraModel camera = pinhole();
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 500.0;
  camera.cx = 319.5;
  camera.cy = 239.5;
  const CameraImage frame = CameraRenderer(world, camera, Lighting::morning).render(rig.robot_T_camera, 0.0, 1);
  cv::Mat grey;
  cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> corners;
  EXPECT_TRUE(cv::findChessboardCorners(grey, cv::Size(7, 7), corners));
  EXPECT_EQ(corners.size(), 49u);

  const LidarSimulator lidar(world, LidarModel::angularGrid());
  const Eigen::Isometry3f world_T_lidar = rig.robot_T_lidar.cast<float>();
  const LidarScan scan = lidar.scan(world_T_lidar, 1);
  int on_board = 0;
  for (std::size_t i = 0; i < scan.labels.size(); ++i)
    if (scan.labels[i] == world.obstacleLabel()) {
      const Eigen::Vector3f p = world_T_lidar * scan.cloud[i].getVector3fMap();
      EXPECT_NEAR(p.x(), 3.49f, 0.05f);
      ++on_board;
    }
  EXPECT_GT(on_board, 20);
}

} // namespace
