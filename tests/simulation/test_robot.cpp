// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/simulation/robot.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

struct Moments {
  double mean{0.0};
  double sd{0.0};
};

Moments
moments(const std::vector<double>& values)
{
  Moments m;
  for (const double v : values)
    m.mean += v;
  m.mean /= static_cast<double>(values.size());
  for (const double v : values)
    m.sd += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(m.sd / static_cast<double>(values.size() - 1));
  return m;
}

TEST(Trajectory, LengthPositionAndCutCorners)
{
  const Trajectory loop({{0, 0}, {10, 0}, {10, 5}, {0, 5}}, true);
  EXPECT_DOUBLE_EQ(loop.length(), 30.0);
  EXPECT_TRUE(loop.position(12.0).isApprox(Eigen::Vector2d(10, 2)));
  EXPECT_TRUE(loop.position(31.0).isApprox(Eigen::Vector2d(1, 0))); // wrapped
  const Pose2 straight = loop.pose(5.0);
  EXPECT_NEAR(straight.y, 0.0, 1e-12);
  EXPECT_NEAR(straight.yaw, 0.0, 1e-9);
  // At the corner the robot cuts across: halfway between (9.5, 0) and (10, 0.5), heading 45°.
  const Pose2 corner = loop.pose(10.0);
  EXPECT_NEAR(corner.x, 9.75, 1e-9);
  EXPECT_NEAR(corner.y, 0.25, 1e-9);
  EXPECT_NEAR(corner.yaw, 3.14159265358979 / 4.0, 1e-6);
  const Trajectory open({{0, 0}, {3, 0}}, false);
  EXPECT_TRUE(open.position(5.0).isApprox(Eigen::Vector2d(3, 0)));
  EXPECT_NE(errorMessage<InvalidParameter>([] { Trajectory({{0, 0}}, false); }).find("waypoints = 1"), std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([] { Trajectory({{0, 0}, {0, 0}, {1, 0}}, false); }).find("coincide"),
            std::string::npos);
}

TEST(RobotSimulator, OdometryDriftGrowsWithDistanceAsTheNoiseModelSays)
{
  // Straight 100 m east: along-track error ≈ wheel scale error · L, cross-track ≈ compass bias · L
  // (per-step noise adds a little: wheel √L · σ_w, compass σ_c · ds · √steps).
  const World world = World::flat(0);
  RobotParameters p;
  p.rate_hz = 8.0;
  const double length = 100.0;
  std::vector<double> along, across;
  for (std::uint32_t seed = 0; seed < 300; ++seed) {
    RobotSimulator robot(world, Trajectory({{0, 0}, {length, 0}}, false), p, seed);
    while (!robot.finished())
      robot.step();
    const RobotState& s = robot.state();
    EXPECT_NEAR(s.true_pose.x, length, 1e-9);
    along.push_back(s.odometry.x - s.true_pose.x);
    across.push_back(s.odometry.y - s.true_pose.y);
  }
  const double steps = length / (p.speed_mps / p.rate_hz);
  const double sd_along = std::hypot(p.wheel_scale_sigma * length, p.wheel_noise_m_per_sqrt_m * std::sqrt(length));
  const double sd_across = std::hypot(p.compass_bias_rad * length, p.compass_noise_rad * length / std::sqrt(steps));
  const Moments a = moments(along), c = moments(across);
  // 300 draws: the sample deviation is within ±15 % of the truth with > 99 % probability.
  EXPECT_NEAR(a.sd, sd_along, 0.15 * sd_along);
  EXPECT_NEAR(c.sd, sd_across, 0.15 * sd_across);
  EXPECT_NEAR(a.mean, 0.0, 4.0 * sd_along / std::sqrt(300.0));
  EXPECT_NEAR(c.mean, 0.0, 4.0 * sd_across / std::sqrt(300.0));
}

TEST(RobotSimulator, ShakesHarderOnCobblestonesThanOnAsphalt)
{
  auto pitchDeviation = [](int class_index) {
    const World world = World::flat(class_index);
    RobotSimulator robot(world, Trajectory({{-15, 0}, {15, 0}}, false), RobotParameters{}, 4);
    std::vector<double> pitch;
    while (!robot.finished()) {
      robot.step();
      const Eigen::Vector3d x = robot.state().world_T_robot.linear().col(0);
      pitch.push_back(std::asin(-x.z()));
    }
    return moments(pitch).sd;
  };
  const double asphalt = pitchDeviation(0), cobblestones = pitchDeviation(1);
  const double ratio = World::defaultMaterials()[1].shake / World::defaultMaterials()[0].shake;
  EXPECT_NEAR(cobblestones / asphalt, ratio, 0.35 * ratio);
  EXPECT_NEAR(asphalt, RobotParameters{}.shake_pitch_rad, 0.4 * RobotParameters{}.shake_pitch_rad);
}

TEST(RobotSimulator, StandsOnASlopeWithItsNoseUp)
{
  World world = World::flat(0);
  Elevation ramp;
  ramp.polygon = {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}};
  ramp.slope = {0.1f, 0.0f};
  world.elevations = {ramp};
  world.finalize();
  RobotParameters still;
  still.shake_pitch_rad = still.shake_roll_rad = 0.0;
  RobotSimulator robot(world, Trajectory({{5.0, 0.0}, {15.0, 0.0}}, false), still, 1);
  const Eigen::Isometry3d& pose = robot.state().world_T_robot;
  EXPECT_NEAR(pose.translation().z(), 0.5, 1e-6);
  // Driving east up a 10 % grade: the forward axis rises by atan(0.1), the left axis stays level.
  const Eigen::Vector3d forward = pose.linear().col(0), left = pose.linear().col(1);
  EXPECT_NEAR(forward.z(), std::sin(std::atan(0.1)), 1e-6);
  EXPECT_NEAR(left.z(), 0.0, 1e-6);
}

TEST(RobotSimulator, DeterministicForASeed)
{
  const World world = World::flat(0);
  auto run = [&](std::uint32_t seed) {
    RobotSimulator robot(world, Trajectory({{0, 0}, {5, 0}, {5, 5}}, false), RobotParameters{}, seed);
    for (int i = 0; i < 50; ++i)
      robot.step();
    return robot.state();
  };
  const RobotState a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.odometry.x, b.odometry.x);
  EXPECT_EQ(a.odometry.yaw, b.odometry.yaw);
  EXPECT_TRUE(a.world_T_robot.isApprox(b.world_T_robot, 0.0));
  EXPECT_NE(a.odometry.x, c.odometry.x);
}

TEST(SensorRig, LidarPitchedDownCameraAboveIt)
{
  const SensorRig rig;
  const Eigen::Vector3d lidar_x = rig.robot_T_lidar.linear().col(0);
  EXPECT_NEAR(std::asin(-lidar_x.z()) * 180.0 / 3.14159265358979, 25.0, 1e-9);
  EXPECT_NEAR(rig.robot_T_lidar.translation().z(), 0.5, 1e-12);
  EXPECT_GT(rig.robot_T_camera.translation().z(), rig.robot_T_lidar.translation().z());
  // The optical axis (camera z) looks forward and down like the LiDAR's x axis.
  EXPECT_TRUE(rig.robot_T_camera.linear().col(2).isApprox(lidar_x, 1e-12));
}

} // namespace
