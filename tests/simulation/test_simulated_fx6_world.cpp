// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/grabber/fx6_codec.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/grabber/simulated_transport.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/robot.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

namespace {

using namespace pcl_terrain;
using Cloud = pcl::PointCloud<pcl::PointXYZI>;

TEST(SimulatedFx6OnAWorld, StreamsTheWorldSeenFromTheTrajectory)
{
  // The simulated FX6 of the grabber, driven along the campus loop: every decoded point, moved
  // into the world with that frame's pose, lies where the world's own ray caster puts it.
  auto world = std::make_shared<const simulation::World>(
      io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml"));
  std::vector<Eigen::Vector2d> waypoints;
  for (const auto& w : world->waypoints)
    waypoints.push_back(w.cast<double>());
  const simulation::Trajectory trajectory(waypoints, true);
  simulation::RobotParameters robot;
  robot.rate_hz = 16.0;
  robot.speed_mps = 4.0; // a quarter metre per frame, so that the frames differ
  const simulation::SensorRig rig;
  fx6::SimulatedTransport::Parameters p;
  p.scene = fx6::makeScene(world);
  p.scene_name = "campus_loop";
  p.trajectory = fx6::makeTrajectoryPoses(world, trajectory, robot, rig, 3);
  p.realtime = false;
  p.start_stamp_us = 1700000000000000ull;
  const auto poses = fx6::makeTrajectoryPoses(world, trajectory, robot, rig, 3);

  fx6::SimulatedTransport sim(p);
  sim.open();
  const auto start = fx6::encodeCommand(fx6::Command::start_ranging);
  sim.write(start.data(), start.size());
  const fx6::ScanGeometry geometry;
  fx6::StreamDecoder decoder;
  fx6::FrameConverter converter;
  std::vector<Cloud> clouds;
  std::vector<std::uint8_t> buffer(8192);
  for (int i = 0; i < 400 && clouds.size() < 6; ++i) {
    const auto r = sim.read(buffer.data(), buffer.size(), std::chrono::milliseconds(20));
    decoder.feed(buffer.data(), r.size, r.host_stamp_us);
    for (fx6::DecodeEvent e; decoder.next(e);) {
      if (e.outcome != fx6::DecodeOutcome::message)
        continue;
      if (e.message.type == fx6::MessageType::xy_data)
        converter.setPattern(fx6::ScanPattern(geometry, e.message.frameIndex(), fx6::decodeXyData(e.message)));
      Cloud cloud;
      if (e.message.type == fx6::MessageType::ranging_data && converter.convert(e.message, cloud, nullptr))
        clouds.push_back(cloud);
    }
  }
  ASSERT_EQ(clouds.size(), 6u);
  for (std::size_t n = 0; n < clouds.size(); ++n) {
    const Eigen::Isometry3f world_T_lidar = poses(n);
    int valid = 0;
    for (const auto& point : clouds[n]) {
      if (!pcl::isFinite(point))
        continue;
      ++valid;
      const Eigen::Vector3f ray = point.getVector3fMap().normalized();
      const simulation::WorldHit hit =
          world->castRay(world_T_lidar.translation(), world_T_lidar.linear() * ray, 20.0f);
      // 4 mm range quantization; the decoded direction is the pattern's.
      EXPECT_NEAR(point.getVector3fMap().norm(), hit.range, 0.003f);
    }
    EXPECT_GT(valid, 1000);
    if (n > 0) {
      EXPECT_GT((poses(n).translation() - poses(n - 1).translation()).norm(), 0.2f);
    }
  }
}

} // namespace
