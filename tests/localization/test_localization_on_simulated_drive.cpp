// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Localization on real pipeline output: two simulated FX6 drives of the campus loop (different
// seeds: other odometry drift, shaking and noise); the map of the first is built from its grids by
// CellProjector, TemporalFusion and ElevationFilter, and the second localizes on it from its own
// odometry and grids.

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/localization/monte_carlo_localization.h>
#include <pcl_terrain/localization/terrain_segments.h>
#include <pcl_terrain/mapping/cell_projection.h>
#include <pcl_terrain/mapping/elevation_filter.h>
#include <pcl_terrain/mapping/temporal_fusion.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace pcl_terrain;

struct CampusLoop {
  simulation::World world;
  PipelineConfig config;
  std::vector<std::string> classes; // terrain classes, without `obstacle`

  CampusLoop()
  : world(io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml"))
  , config(io::loadPipelineConfig(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/fx6_dataset2.yaml"))
  {
    classes = world.classNames();
    classes.pop_back();
  }

  simulation::DriveSimulator
  drive(std::uint32_t seed) const
  {
    std::vector<Eigen::Vector2d> waypoints;
    for (const Eigen::Vector2f& w : world.waypoints)
      waypoints.push_back(w.cast<double>());
    simulation::DriveSimulationParameters parameters;
    parameters.with_camera = false;
    parameters.seed = seed;
    return simulation::DriveSimulator(world, simulation::Trajectory(waypoints, world.closed_loop), parameters);
  }

  /** The true class of each grid cell (majority of its points), no_class for obstacles. */
  std::vector<int>
  terrainLabels(const TerrainGrid& grid, const std::vector<int>& point_labels) const
  {
    std::vector<int> labels = majorityCellLabels(grid, point_labels, static_cast<int>(classes.size()) + 1);
    for (int c = 0; c < grid.size(); ++c)
      if (!grid.isClassifiable(c) || labels[static_cast<std::size_t>(c)] >= static_cast<int>(classes.size()))
        labels[static_cast<std::size_t>(c)] = no_class;
    return labels;
  }
};

/** The robot's planar odometry pose as a 3-D transform. */
Eigen::Isometry3d
odometryPose(const simulation::Pose2& odometry)
{
  return Eigen::Translation3d(odometry.x, odometry.y, 0.0) * Eigen::AngleAxisd(odometry.yaw, Eigen::Vector3d::UnitZ());
}

/** The map of drive `seed`: an ideal classifier's cells (0.85 for the true class) and the heights,
 * placed by the true LiDAR poses (world frame: the test then measures localization alone) or, as
 * in §6.7, by the drive's odometry (its odometry frame, which drifts away from the world's). */
TerrainMap
mapOfDrive(const CampusLoop& loop, std::uint32_t seed, bool from_odometry)
{
  const Eigen::Isometry3d robot_T_lidar = simulation::DriveSimulationParameters().rig.robot_T_lidar;
  TerrainMapParameters map_parameters;
  map_parameters.class_names = loop.classes;
  const int k = static_cast<int>(loop.classes.size());
  std::optional<TerrainMap> map;
  const CellProjector projector;
  const TemporalFusion fusion(TemporalFusionParameters(), k);
  const ElevationFilter elevation;
  LidarGridPipeline pipeline(loop.config);
  simulation::DriveSimulator simulator = loop.drive(seed);
  while (!simulator.done()) {
    const simulation::SimulatedFrame frame = simulator.next();
    const LidarGridFrame lidar = pipeline.process(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(frame.scan.cloud));
    const TerrainGrid& grid = lidar.grid;
    const Eigen::Isometry3d map_T_lidar = from_odometry ? odometryPose(frame.robot.odometry) * robot_T_lidar : frame.world_T_lidar;
    if (!map)
      map.emplace(map_parameters, map_T_lidar.translation().head<2>());
    const std::vector<int> labels = loop.terrainLabels(grid, frame.scan.labels);
    ProbabilityMatrix p = ProbabilityMatrix::Constant(grid.size(), k, 0.15f / static_cast<float>(k - 1));
    std::vector<bool> classified(static_cast<std::size_t>(grid.size()), false);
    for (int c = 0; c < grid.size(); ++c)
      if (labels[static_cast<std::size_t>(c)] != no_class) {
        p(c, labels[static_cast<std::size_t>(c)]) = 0.85f;
        classified[static_cast<std::size_t>(c)] = true;
      }
    const Eigen::Isometry3d map_T_ground = map_T_lidar * grid.groundFromSensor().inverse().cast<double>();
    fusion.update(*map, projector.project(grid.geometry(), map_T_ground, p, classified, *map), frame.robot.stamp_s);
    std::vector<float> points; // x, y in the map, height above the ground plane
    for (int c = 0; c < grid.size(); ++c) {
      const auto indices = grid.pointIndices(c);
      const auto heights = grid.pointHeights(c);
      for (std::size_t i = 0; i < indices.size(); ++i) {
        const Eigen::Vector3d p_map = map_T_lidar * (*lidar.valid)[static_cast<std::size_t>(indices.begin()[i])].getVector3fMap().cast<double>();
        points.insert(points.end(), {static_cast<float>(p_map.x()), static_cast<float>(p_map.y()), heights.begin()[i]});
      }
    }
    elevation.update(*map, Eigen::Map<const Eigen::Matrix3Xf>(points.data(), 3, static_cast<Eigen::Index>(points.size() / 3)),
                     lidar.ground.height_variance, frame.robot.stamp_s);
  }
  return *map;
}

/** The world's true terrain at 20 cm over its map extent. */
TerrainMap
trueMap(const CampusLoop& loop)
{
  TerrainMapParameters parameters;
  parameters.class_names = loop.classes;
  const Eigen::Vector2d low = loop.world.map_min.cast<double>(), high = loop.world.map_max.cast<double>();
  TerrainMap map(parameters, low, ((high - low) / parameters.resolution).array().ceil().cast<int>());
  map.classProbabilities().setZero();
  for (auto it = map.begin(); it != map.end(); ++it) {
    const TerrainMap::Position centre = map.position(*it);
    map.classProbabilities()(loop.world.classAt(static_cast<float>(centre.x()), static_cast<float>(centre.y())), it.linearIndex()) = 1.0f;
    map.observations()[it.linearIndex()] = 1;
  }
  return map;
}

/** What localizing a drive on a map gave: errors against the true pose in the world frame. */
struct DriveScore {
  int frames{0};
  double mean_error_m{0.0}, odometry_mean_error_m{0.0}, worst_error_m{0.0};
  int right_segment{0}, odometry_right_segment{0}; // frames in the true terrain segment (§6.7)
};

/** Localizes drive `seed` on `map` from its odometry and grids, with 15 % of the labels wrong. */
DriveScore
localizeDrive(const CampusLoop& loop, const TerrainMap& map, std::uint32_t seed)
{
  MonteCarloLocalization mcl(map, loop.classes);
  LidarGridPipeline pipeline(loop.config);
  simulation::DriveSimulator simulator = loop.drive(seed);
  const Eigen::Isometry3d robot_T_lidar = simulation::DriveSimulationParameters().rig.robot_T_lidar;
  std::mt19937 rng{11};
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> other(1, static_cast<int>(loop.classes.size()) - 1);
  const TerrainSegments segments(trueMap(loop));
  DriveScore score;
  while (!simulator.done()) {
    const simulation::SimulatedFrame frame = simulator.next();
    const LidarGridFrame lidar = pipeline.process(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(frame.scan.cloud));
    std::vector<int> labels = loop.terrainLabels(lidar.grid, frame.scan.labels);
    for (int& label : labels) // a classifier that errs on 15 % of the cells
      if (label != no_class && uniform(rng) < 0.15)
        label = (label + other(rng)) % static_cast<int>(loop.classes.size());
    const Eigen::Isometry3d robot_T_ground = robot_T_lidar * lidar.grid.groundFromSensor().inverse().cast<double>();
    const simulation::Pose2& odometry = frame.robot.odometry;
    if (score.frames == 0)
      mcl.initializeAround(Pose2d(odometry.x, odometry.y, odometry.yaw)); // both frames start at the true pose
    const LocalizationResult result =
        mcl.update(Pose2d(odometry.x, odometry.y, odometry.yaw), makeLocalizationObservation(lidar.grid, labels, robot_T_ground));
    const simulation::Pose2& truth = frame.robot.true_pose;
    const double error = std::hypot(result.pose.x() - truth.x, result.pose.y() - truth.y);
    score.mean_error_m += error;
    score.worst_error_m = std::max(score.worst_error_m, error);
    score.odometry_mean_error_m += std::hypot(odometry.x - truth.x, odometry.y - truth.y);
    const int true_segment = segments.segmentAt(TerrainMap::Position(truth.x, truth.y));
    score.right_segment += segments.segmentAt(result.pose.head<2>()) == true_segment;
    score.odometry_right_segment += segments.segmentAt(TerrainMap::Position(odometry.x, odometry.y)) == true_segment;
    ++score.frames;
  }
  score.mean_error_m /= score.frames;
  score.odometry_mean_error_m /= score.frames;
  return score;
}

TEST(MonteCarloLocalization, FollowsAnotherDriveOfTheCampusLoop)
{
  const CampusLoop loop;
  const DriveScore score = localizeDrive(loop, mapOfDrive(loop, 1, false), 2);
  // Seen at commit time: 960 frames, mean error 0.14 m against the odometry's 0.67 m, worst
  // 1.25 m; of the loop's 9 true terrain segments (§6.7) the estimate names the right one in 957
  // frames, the odometry alone in 942 (the misses are frames at segment borders).
  ASSERT_GT(score.frames, 500);
  EXPECT_LT(score.mean_error_m, 0.5 * score.odometry_mean_error_m) << "worst " << score.worst_error_m << " m";
  EXPECT_LT(score.mean_error_m, 0.4);
  EXPECT_GT(static_cast<double>(score.right_segment) / score.frames, 0.97)
      << "odometry " << score.odometry_right_segment << " of " << score.frames;
  EXPECT_GT(score.right_segment, score.odometry_right_segment);
}

TEST(MonteCarloLocalization, FollowsAnotherDriveOnAMapInTheMappingDrivesOdometry)
{
  const CampusLoop loop;
  const DriveScore score = localizeDrive(loop, mapOfDrive(loop, 1, true), 2);
  // The map now drifts with the mapping drive's odometry, and the estimate with it: seen at commit
  // time a mean error of 0.61 m against the world (odometry alone 0.67 m), worst 1.35 m, the
  // right segment in 942 of 960 frames (odometry alone 942). No jump: the estimate stays with the
  // bulk of the particles.
  ASSERT_GT(score.frames, 500);
  EXPECT_LT(score.worst_error_m, 2.5);
  EXPECT_LT(score.mean_error_m, score.odometry_mean_error_m);
  EXPECT_GT(static_cast<double>(score.right_segment) / score.frames, 0.95);
}

} // namespace
