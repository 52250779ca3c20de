// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/lidar_simulator.h>
#include <pcl_terrain/simulation/robot.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::samePointBits;

constexpr float deg = 3.14159265358979f / 180.0f;

/** A model without any noise or invalid returns: geometry only. */
LidarModel
exactModel(LidarModel model)
{
  model.range_noise_m = 0.0f;
  model.range_quantum_m = 0.0f;
  model.intensity_noise = 0.0f;
  model.dropout_fraction = 0.0f;
  model.outlier_fraction = 0.0f;
  model.detection_threshold = 0.0f;
  return model;
}

/** A world whose materials have no relief, so that returns lie exactly on z = 0. */
World
flatReliefWorld(World world)
{
  for (Material& m : world.materials) {
    m.amplitude_m = 0.0f;
    m.density = 0.0f;
    m.reflectance_sigma = 0.0f;
    m.shiny_fraction = 0.0f;
    m.relief = Relief::smooth;
  }
  world.finalize();
  return world;
}

Eigen::Isometry3f
poseAt(float x, float y, float yaw, const Eigen::Isometry3d& robot_T_lidar, float z = 0.0f)
{
  Eigen::Isometry3d world_T_robot = Eigen::Isometry3d::Identity();
  world_T_robot.translation() = Eigen::Vector3d(x, y, z);
  world_T_robot.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return (world_T_robot * robot_T_lidar).cast<float>();
}

TEST(LidarSimulator, PointOnAPlaneAtTheKnownRangeAndAngle)
{
  const World world = flatReliefWorld(World::flat(0));
  // One beam 10° below the sensor's x axis, sensor 0.5 m high pitched 25° down: the beam meets the
  // ground 35° below the horizon at range 0.5 / sin 35°.
  LidarModel model = exactModel(LidarModel::angularGrid(1, 1, 0.0f, 0.0f));
  model.directions = {Eigen::Vector3f(std::cos(10.0f * deg), 0.0f, -std::sin(10.0f * deg))};
  const LidarSimulator lidar(world, model);
  const Eigen::Isometry3f world_T_lidar = poseAt(0.0f, 0.0f, 0.0f, SensorRig::lidarMounting(0.0, 0.5, 25.0));
  const LidarScan scan = lidar.scan(world_T_lidar, 1);
  const float expected_range = 0.5f / std::sin(35.0f * deg);
  ASSERT_EQ(scan.kinds[0], ReturnKind::valid);
  EXPECT_NEAR(scan.cloud[0].getVector3fMap().norm(), expected_range, 1e-5f);
  const Eigen::Vector3f world_point = world_T_lidar * scan.cloud[0].getVector3fMap();
  EXPECT_NEAR(world_point.z(), 0.0f, 1e-5f);
  EXPECT_NEAR(world_point.x(), 0.5f / std::tan(35.0f * deg), 1e-5f);
  // Asphalt: I = ρ cos^k θ (θ from the normal = 55°) · (1 + gain · (r − 2 m)), 12-bit.
  const Material& asphalt = world.materials[0];
  const float rho = world.patchReflectance(world.regionAt(0.7f, 0.0f));
  const float expected_intensity =
      std::floor(rho * std::pow(std::cos(55.0f * deg), asphalt.incidence_exponent) *
                 (1.0f + asphalt.range_gain * (expected_range - 2.0f)) * 4096.0f) /
      4096.0f;
  EXPECT_NEAR(scan.cloud[0].intensity, expected_intensity, 1.0f / 4096.0f + 1e-6f);
}

TEST(LidarSimulator, LabelsAreTheWorldsClassUnderEachPoint)
{
  const World world = flatReliefWorld(io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml"));
  const LidarSimulator lidar(world, exactModel(LidarModel::angularGrid()));
  const SensorRig rig;
  int terrain = 0, obstacles = 0;
  std::vector<bool> object_seen(world.object_classes.size(), false);
  for (const Eigen::Vector3f& pose : {Eigen::Vector3f(14.0f, 0.0f, 0.0f), Eigen::Vector3f(40.0f, 9.0f, 1.57f),
                                     Eigen::Vector3f(27.0f, 20.0f, 3.14f), Eigen::Vector3f(9.0f, -3.0f, -1.57f)}) {
    const Eigen::Isometry3f world_T_lidar =
        poseAt(pose.x(), pose.y(), pose.z(), rig.robot_T_lidar, world.groundHeight(pose.x(), pose.y()));
    const LidarScan scan = lidar.scan(world_T_lidar, 3);
    for (std::size_t i = 0; i < scan.labels.size(); ++i) {
      if (scan.labels[i] == no_class)
        continue;
      const Eigen::Vector3f p = world_T_lidar * scan.cloud[i].getVector3fMap();
      if (scan.labels[i] == world.obstacleLabel()) {
        // On an obstacle: the world's own ray toward the point meets an obstacle there.
        const Eigen::Vector3f origin = world_T_lidar.translation();
        const WorldHit hit = world.castRay(origin, (p - origin).normalized());
        EXPECT_GE(hit.obstacle, 0);
        EXPECT_NEAR(hit.range, (p - origin).norm(), 1e-3f);
        // … and the point carries that obstacle's object class (wall, bench, tree, …).
        ASSERT_GE(scan.objects[i], 0);
        EXPECT_EQ(world.object_classes[static_cast<std::size_t>(scan.objects[i])],
                  world.obstacles[static_cast<std::size_t>(hit.obstacle)].object_class);
        object_seen[static_cast<std::size_t>(scan.objects[i])] = true;
        ++obstacles;
      }
      else {
        // On the ground (the loop has a ramp, a plateau and a kerb): at its height, or on a step's face.
        const Eigen::Vector3f origin = world_T_lidar.translation();
        const WorldHit hit = world.castRay(origin, (p - origin).normalized());
        EXPECT_EQ(hit.obstacle, -1);
        EXPECT_EQ(scan.objects[i], no_class);
        EXPECT_NEAR(hit.range, (p - origin).norm(), 1e-3f);
        if (hit.normal.z() > 0.5f) {
          EXPECT_NEAR(p.z(), world.groundHeight(p.x(), p.y()), 1e-4f);
          EXPECT_EQ(scan.labels[i], world.classAt(p.x(), p.y())) << "at " << p.transpose();
        }
        ++terrain;
      }
    }
  }
  EXPECT_GT(terrain, 4000);
  EXPECT_GT(obstacles, 50);
  EXPECT_GE(std::count(object_seen.begin(), object_seen.end(), true), 2);
}

TEST(LidarSimulator, PointsOnAKerbTopHaveTheKerbHeight)
{
  // Road z = 0, a sidewalk 12 cm high from x = 2 m on (beyond the LiDAR's reach); the LiDAR
  // 0.5 m above the road at x = 0, looking east and down.
  World world = World::flat(0);
  Elevation sidewalk;
  sidewalk.polygon = {{2, -20}, {20, -20}, {20, 20}, {2, 20}};
  sidewalk.height_m = 0.12f;
  world.elevations = {sidewalk};
  world = flatReliefWorld(world);
  const LidarSimulator lidar(world, exactModel(LidarModel::angularGrid()));
  const Eigen::Isometry3f world_T_lidar = poseAt(0.0f, 0.0f, 0.0f, SensorRig().robot_T_lidar);
  const LidarScan scan = lidar.scan(world_T_lidar, 5);
  int on_top = 0, on_road = 0, on_face = 0;
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    if (scan.kinds[i] != ReturnKind::valid)
      continue;
    const Eigen::Vector3f p = world_T_lidar * scan.cloud[i].getVector3fMap();
    if (p.x() > 2.0f + 1e-3f) {
      EXPECT_NEAR(p.z(), 0.12f, 1e-4f) << p.transpose();
      ++on_top;
    }
    else if (p.x() < 2.0f - 1e-3f) {
      EXPECT_NEAR(p.z(), 0.0f, 1e-4f) << p.transpose();
      ++on_road;
    }
    else {
      EXPECT_GE(p.z(), -1e-4f);
      EXPECT_LE(p.z(), 0.12f + 1e-4f);
      ++on_face;
    }
  }
  EXPECT_GT(on_top, 200);
  EXPECT_GT(on_road, 200);
  EXPECT_GT(on_face, 0);
}

TEST(LidarSimulator, DeterministicForASeed)
{
  const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  const LidarSimulator lidar(world, LidarModel::angularGrid());
  const Eigen::Isometry3f pose = poseAt(14.0f, 0.0f, 0.0f, SensorRig().robot_T_lidar);
  const LidarScan a = lidar.scan(pose, 5), b = lidar.scan(pose, 5), c = lidar.scan(pose, 6);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  EXPECT_TRUE(samePointBits(a.cloud, b.cloud));
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_FALSE(samePointBits(a.cloud, c.cloud));
}

TEST(LidarSimulator, InvalidReturnsAreNanWithIntensityZero)
{
  const World world = World::flat(0);
  LidarModel model = LidarModel::angularGrid();
  model.dropout_fraction = 0.1f;
  model.outlier_fraction = 0.05f;
  const LidarSimulator lidar(world, model);
  // Level sensor: the upper half of the beams sees the sky (no return); far beams exceed 16 m.
  const LidarScan scan = lidar.scan(poseAt(0.0f, 0.0f, 0.0f, SensorRig::lidarMounting(0.0, 0.5, 0.0)), 9);
  int no_return = 0, dropout = 0, outliers = 0;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    const bool finite = pcl::isFinite(scan.cloud[i]);
    switch (scan.kinds[i]) {
    case ReturnKind::valid:
      EXPECT_TRUE(finite);
      EXPECT_GT(scan.cloud[i].intensity, 0.0f);
      EXPECT_FLOAT_EQ(scan.cloud[i].intensity * 4096.0f, std::round(scan.cloud[i].intensity * 4096.0f));
      break;
    case ReturnKind::outlier:
      ++outliers;
      EXPECT_TRUE(finite);
      EXPECT_EQ(scan.labels[i], no_class);
      break;
    default:
      no_return += scan.kinds[i] == ReturnKind::no_return;
      dropout += scan.kinds[i] == ReturnKind::dropout;
      EXPECT_FALSE(finite);
      EXPECT_EQ(scan.cloud[i].intensity, 0.0f);
      EXPECT_EQ(scan.labels[i], no_class);
    }
  }
  EXPECT_GT(no_return, 29 * 29); // every beam at or above the horizon, and the far ones below it
  EXPECT_GT(dropout, 0);
  EXPECT_GT(outliers, 0);
}

TEST(LidarSimulator, GrassReflectsMoreThanAsphalt)
{
  // §4.2: chlorophyll reflects near-infrared strongly; the means differ, the spreads overlap.
  auto meanIntensity = [](int class_index) {
    const World world = World::flat(class_index);
    const LidarSimulator lidar(world, LidarModel::angularGrid());
    double sum = 0.0;
    int n = 0;
    for (std::uint32_t seed = 0; seed < 5; ++seed) {
      const LidarScan scan = lidar.scan(poseAt(0.0f, 0.0f, 0.0f, SensorRig().robot_T_lidar), seed);
      for (std::size_t i = 0; i < scan.cloud.size(); ++i)
        if (scan.labels[i] == class_index) {
          sum += scan.cloud[i].intensity;
          ++n;
        }
    }
    return sum / n;
  };
  EXPECT_GT(meanIntensity(2), 1.25 * meanIntensity(0));
}

TEST(LidarModel, RejectsDirectionsOfTheWrongCount)
{
  LidarModel model = LidarModel::angularGrid();
  model.directions.pop_back();
  EXPECT_NE(errorMessage<InvalidParameter>([&] { model.validate(); }).find("directions = 1710"), std::string::npos);
}

} // namespace
