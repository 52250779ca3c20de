// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The drive simulator and the elevation raster of a world, computed by hand.
#include <error_message.h>
#include <sample_worlds.h>
#include <test_clouds.h>
#include <two_pattern_lidar.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::samePointBits;
using pcl_terrain_test::twoPatternLidar;

using pcl_terrain_test::worlds_dir;

TEST(RasterizeElevation, ObstacleTopsAboveTheLocalGroundByHand)
{
  World world = World::flat(0);
  world.map_min = {0.0f, 0.0f};
  world.map_max = {4.0f, 2.0f};
  // A plateau 0.3 m high over x ≥ 2 with a 1 m box on it, turned 90° (a square: the same
  // footprint); a post of radius 0.4 m and 0.5 m height on the ground at (1, 1).
  Elevation plateau;
  plateau.polygon = {{2, -1}, {5, -1}, {5, 3}, {2, 3}};
  plateau.height_m = 0.3f;
  world.elevations = {plateau};
  Obstacle box;
  box.centre = {3.0f, 1.0f};
  box.size = {1.0f, 0.6f};
  box.yaw_rad = 1.5707963f; // 0.6 along x, 1.0 along y: covers x ∈ [2.7, 3.3], y ∈ [0.5, 1.5]
  box.z_min_m = 0.3f;
  box.z_max_m = 1.3f;
  Obstacle post;
  post.shape = Shape::cylinder;
  post.centre = {1.0f, 1.0f};
  post.size = {0.4f, 0.0f};
  post.z_max_m = 0.5f;
  Obstacle roof; // 1.2 m above the ground, over the post: an overhang that does not count
  roof.centre = {1.0f, 1.0f};
  roof.size = {2.0f, 2.0f};
  roof.z_min_m = 1.2f;
  roof.z_max_m = 1.4f;
  world.obstacles = {box, post, roof};
  world.finalize();
  const cv::Mat heights = rasterizeElevation(world, 0.5);
  ASSERT_EQ(heights.type(), CV_32FC1);
  ASSERT_EQ(heights.cols, 8);
  ASSERT_EQ(heights.rows, 4);
  // Cell centres lie at 0.25 + 0.5 k; row 0 is the north row.
  const auto at = [&](double x, double y) { return heights.at<float>(3 - static_cast<int>(y / 0.5), static_cast<int>(x / 0.5)); };
  EXPECT_NEAR(at(2.75, 0.75), 1.0f, 1e-6f); // the box's 1.3 m top above the plateau's 0.3 m
  EXPECT_NEAR(at(3.25, 1.25), 1.0f, 1e-6f);
  EXPECT_EQ(at(2.25, 0.75), 0.0f);          // x = 2.25 < 2.7: beside the box, the plateau is height 0
  EXPECT_EQ(at(3.25, 1.75), 0.0f);          // y = 1.75 > 1.5
  EXPECT_EQ(at(0.75, 0.75), 0.5f);          // 0.354 m from the post's axis
  EXPECT_EQ(at(1.25, 1.25), 0.5f);
  EXPECT_EQ(at(0.25, 0.75), 0.0f);          // 0.79 m away, under the roof only
  // With a clearance above the roof's 1.2 m it stands like the others.
  const cv::Mat low_clearance = rasterizeElevation(world, 0.5, 1.5f);
  EXPECT_NEAR(low_clearance.at<float>(3 - 1, 0), 1.4f, 1e-6f); // (0.25, 0.75) under the roof
  EXPECT_NE(errorMessage<InvalidParameter>([&] { rasterizeElevation(world, 0.0); }).find("resolution_m = 0; expected > 0"),
            std::string::npos);
}

TEST(DriveSimulator, AlternatesScanPatternsFrameByFrame)
{
  const World world = io::readWorld(worlds_dir + "two_patches.yaml");
  DriveSimulationParameters parameters;
  parameters.frames = 4;
  parameters.with_camera = false;
  parameters.lidar = twoPatternLidar();
  DriveSimulator simulator(world, Trajectory({{0.0, 0.0}, {5.0, 0.0}}, false), parameters);
  const LidarSimulator lidar(world, parameters.lidar);
  for (std::size_t k = 0; k < 4; ++k) {
    const SimulatedFrame frame = simulator.next();
    EXPECT_EQ(frame.scan_pattern, k % 2);
    // The same scan as the LiDAR alone with that pattern, pose and seed.
    const LidarScan alone = lidar.scan(frame.world_T_lidar.cast<float>(), deriveSeed(parameters.seed, k, 2), k % 2);
    EXPECT_TRUE(samePointBits(frame.scan.cloud, alone.cloud));
  }
  EXPECT_NE(errorMessage<InvalidParameter>([&] { lidar.scan(Eigen::Isometry3f::Identity(), 1, 2); })
                .find("pattern = 2; expected < 2"),
            std::string::npos);
}

} // namespace
