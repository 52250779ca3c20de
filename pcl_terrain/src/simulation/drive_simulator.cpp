// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::simulation {

std::uint32_t
deriveSeed(std::uint32_t seed, std::uint64_t index, std::uint32_t stream)
{
  std::uint64_t h = (static_cast<std::uint64_t>(seed) << 32) ^ (index * 0x9E3779B97F4A7C15ull) ^
                    (static_cast<std::uint64_t>(stream) * 0xC2B2AE3D27D4EB4Full);
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return static_cast<std::uint32_t>(h);
}

CameraModel
DriveSimulationParameters::defaultCamera()
{
  CameraModel camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = 500.0;
  camera.fy = 500.0;
  camera.cx = 319.5;
  camera.cy = 239.5;
  camera.distortion = {{-0.12, 0.03, 0.0, 0.0, 0.0}};
  return camera;
}

DriveSimulator::DriveSimulator(const World& world, Trajectory trajectory, DriveSimulationParameters parameters)
: world_(world)
, parameters_(std::move(parameters))
, robot_(world, std::move(trajectory), parameters_.robot, deriveSeed(parameters_.seed, 0, 1))
, lidar_(world, parameters_.lidar)
{
  if (parameters_.image_every == 0)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::DriveSimulator] image_every = 0; expected >= 1");
  parameters_.camera.camera_T_lidar = parameters_.rig.cameraTLidar();
  if (parameters_.with_camera) {
    renderer_ = std::make_unique<CameraRenderer>(world_, parameters_.camera, parameters_.lighting);
    renderer_->setThreads(parameters_.camera_threads);
  }
  if (parameters_.frames > 0) {
    frame_count_ = parameters_.frames;
  }
  else {
    const double step = parameters_.robot.speed_mps / parameters_.robot.rate_hz;
    const double length = robot_.trajectory().length();
    frame_count_ = robot_.trajectory().closed() ? static_cast<std::size_t>(std::ceil(length / step))
                                                : static_cast<std::size_t>(std::floor(length / step)) + 1;
  }
}

SimulatedFrame
DriveSimulator::next()
{
  if (done())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::DriveSimulator::next] all " << frame_count_
                                                                                              << " frames were produced");
  SimulatedFrame frame;
  frame.index = next_index_;
  if (next_index_ > 0)
    robot_.step();
  frame.robot = robot_.state();
  frame.world_T_lidar = frame.robot.world_T_robot * parameters_.rig.robot_T_lidar;
  frame.scan_pattern = frame.index % parameters_.lidar.patternCount();
  frame.scan = lidar_.scan(frame.world_T_lidar.cast<float>(), deriveSeed(parameters_.seed, frame.index, 2),
                           frame.scan_pattern);
  if (renderer_ && frame.index % parameters_.image_every == 0)
    frame.camera = renderer_->render(frame.robot.world_T_robot * parameters_.rig.robot_T_camera, frame.robot.stamp_s,
                                     deriveSeed(parameters_.seed, frame.index, 3));
  ++next_index_;
  return frame;
}

namespace {

/** Rows and columns of a raster of the world's map extent at `resolution_m`. */
cv::Size
rasterSize(const World& world, double resolution_m, const char* function)
{
  if (!(resolution_m > 0.0))
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::" << function << "] resolution_m = " << resolution_m
                                                                    << "; expected > 0");
  return {static_cast<int>(std::ceil((world.map_max.x() - world.map_min.x()) / resolution_m)),
          static_cast<int>(std::ceil((world.map_max.y() - world.map_min.y()) / resolution_m))};
}

/** Whether an obstacle's footprint covers (x, y). */
bool
covers(const Obstacle& obstacle, const Eigen::Vector2f& point)
{
  const Eigen::Vector2f offset = point - obstacle.centre;
  if (obstacle.shape == Shape::cylinder)
    return offset.norm() <= obstacle.size.x();
  const Eigen::Vector2f local = Eigen::Rotation2Df(-obstacle.yaw_rad) * offset;
  return std::abs(local.x()) <= 0.5f * obstacle.size.x() && std::abs(local.y()) <= 0.5f * obstacle.size.y();
}

} // namespace

Trajectory
worldTrajectory(const World& world)
{
  if (world.waypoints.size() < 2)
    PCL_TERRAIN_THROW(InvalidInput, "the world has " << world.waypoints.size() << " waypoints; expected at least 2 for a trajectory");
  std::vector<Eigen::Vector2d> waypoints;
  for (const Eigen::Vector2f& w : world.waypoints)
    waypoints.push_back(w.cast<double>());
  return Trajectory(std::move(waypoints), world.closed_loop);
}

cv::Mat
rasterizeTerrain(const World& world, double resolution_m)
{
  const cv::Size size = rasterSize(world, resolution_m, "rasterizeTerrain");
  const int cols = size.width, rows = size.height;
  cv::Mat raster(rows, cols, CV_8UC1);
  const double y1 = world.map_min.y() + rows * resolution_m;
  for (int r = 0; r < rows; ++r) {
    auto* out = raster.ptr<std::uint8_t>(r);
    const auto y = static_cast<float>(y1 - (r + 0.5) * resolution_m);
    for (int c = 0; c < cols; ++c)
      out[c] = static_cast<std::uint8_t>(
          world.classAt(static_cast<float>(world.map_min.x() + (c + 0.5) * resolution_m), y));
  }
  return raster;
}

cv::Mat
rasterizeElevation(const World& world, double resolution_m, float overhang_clearance_m)
{
  const cv::Size size = rasterSize(world, resolution_m, "rasterizeElevation");
  cv::Mat raster(size, CV_32FC1, cv::Scalar(0.0f));
  const double y1 = world.map_min.y() + size.height * resolution_m;
  const auto centre_of = [&](int row, int col) {
    return Eigen::Vector2f(static_cast<float>(world.map_min.x() + (col + 0.5) * resolution_m),
                           static_cast<float>(y1 - (row + 0.5) * resolution_m));
  };
  // Each obstacle visits only the cells of its bounding square: a campus has hundreds of them.
  for (const Obstacle& obstacle : world.obstacles) {
    const float reach = obstacle.shape == Shape::cylinder ? obstacle.size.x() : 0.5f * obstacle.size.norm();
    const int col0 = std::max(0, static_cast<int>(std::floor((obstacle.centre.x() - reach - world.map_min.x()) / resolution_m)));
    const int col1 = std::min(size.width - 1, static_cast<int>(std::floor((obstacle.centre.x() + reach - world.map_min.x()) / resolution_m)));
    const int row0 = std::max(0, static_cast<int>(std::floor((y1 - obstacle.centre.y() - reach) / resolution_m)));
    const int row1 = std::min(size.height - 1, static_cast<int>(std::floor((y1 - obstacle.centre.y() + reach) / resolution_m)));
    for (int row = row0; row <= row1; ++row)
      for (int col = col0; col <= col1; ++col) {
        const Eigen::Vector2f centre = centre_of(row, col);
        const float ground = world.groundHeight(centre.x(), centre.y());
        if (obstacle.z_min_m - ground > overhang_clearance_m || !covers(obstacle, centre))
          continue;
        float& height = raster.at<float>(row, col);
        height = std::max(height, obstacle.z_max_m - ground);
      }
  }
  return raster;
}

} // namespace pcl_terrain::simulation
