// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>
#include <pcl_terrain/simulation/lidar_simulator.h>
#include <pcl_terrain/simulation/robot.h>

#include "campus_drive.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>

namespace {

using pcl_terrain::SpatioTemporalPipeline;
using pcl_terrain::TerrainClassifier;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::CampusDrive;
using pcl_terrain_test::errorMessage;

/** Layers equal, NaN = NaN. */
void
expectSameMap(const TerrainMap& a, const TerrainMap& b)
{
  ASSERT_TRUE((a.size() == b.size()).all());
  EXPECT_TRUE(a.origin().isApprox(b.origin()));
  for (int c = 0; c < a.cellCount(); ++c) {
    if (a.observations()[c] > 0) {
      EXPECT_EQ(a.classProbabilities().col(c), b.classProbabilities().col(c)) << c;
    }
    EXPECT_EQ(a.observations()[c], b.observations()[c]) << c;
    EXPECT_EQ(a.mostProbableClass(c), b.mostProbableClass(c)) << c;
    EXPECT_TRUE(a.heights()[c] == b.heights()[c] || (std::isnan(a.heights()[c]) && std::isnan(b.heights()[c]))) << c;
    EXPECT_TRUE(a.stamps()[c] == b.stamps()[c] || (std::isnan(a.stamps()[c]) && std::isnan(b.stamps()[c]))) << c;
  }
}

TEST(SpatioTemporalPipeline, EqualsTheStagesComposedByHand)
{
  const CampusDrive& campus = CampusDrive::get();
  TerrainClassifier classifier(campus.lidar_forest);
  classifier.setSpatialModel(campus.spatial);
  SpatioTemporalPipeline pipeline(campus.config, classifier);

  pcl_terrain::LidarGridPipeline lidar(campus.config);
  const pcl_terrain::CellProjector projector;
  const pcl_terrain::TemporalFusion fusion({}, classifier.lidarForest().classCount());
  const pcl_terrain::ElevationFilter elevation;
  std::optional<TerrainMap> by_hand;
  for (const auto& frame : campus.drive.frames) {
    const auto result = pipeline.process(frame.cloud, frame.world_T_lidar, frame.record.stamp_s);
    const auto grid = lidar.process(frame.cloud);
    const auto classified = classifier.classify(grid);
    if (!by_hand)
      by_hand.emplace(pipeline.mapParameters(), frame.world_T_lidar.translation().head<2>());
    std::vector<bool> labelled(classified.cellwise.size());
    for (std::size_t c = 0; c < labelled.size(); ++c)
      labelled[c] = classified.cellwise[c] >= 0;
    const Eigen::Isometry3d map_T_ground = frame.world_T_lidar * grid.grid.groundFromSensor().inverse().cast<double>();
    fusion.update(*by_hand, projector.project(grid.grid.geometry(), map_T_ground, classified.spatial_probabilities, labelled, *by_hand),
                  frame.record.stamp_s);
    elevation.update(*by_hand, pcl_terrain::gridPointsInMap(grid, frame.world_T_lidar), grid.ground.height_variance, frame.record.stamp_s);

    EXPECT_EQ(result.classification.spatial, classified.spatial);
    EXPECT_TRUE(result.map_T_ground.isApprox(map_T_ground));
    EXPECT_NEAR(result.times.total(),
                result.times.lidar.total() + result.times.forest_ms + result.times.crf_ms + result.times.map_ms + result.times.elevation_ms,
                1e-9);
    EXPECT_GT(result.times.map_ms, 0.0);
  }
  expectSameMap(pipeline.map(), *by_hand);
  EXPECT_GT(pipeline.map().growthCount(), 0);
}

TEST(SpatioTemporalPipeline, MapOfTheDriveMostlyAgreesWithTheTrueTerrain)
{
  // Forests trained on this very drive: a floor for the wiring (poses, frames, growth), not an
  // accuracy figure (docs/results-mapping.md has those).
  const CampusDrive& campus = CampusDrive::get();
  SpatioTemporalPipeline pipeline(campus.config, TerrainClassifier(campus.lidar_forest));
  for (const auto& frame : campus.drive.frames)
    pipeline.process(frame.cloud, frame.world_T_lidar, frame.record.stamp_s);
  const TerrainMap& map = pipeline.map();
  const auto& names = map.parameters().class_names;
  const auto& drive_names = campus.drive.info.class_names;
  int scored = 0, right = 0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int label = map.mostProbableClass(it.linearIndex());
    const TerrainMap::Position centre = map.position(*it);
    const int truth = campus.drive.terrain_map.classAt(centre.x(), centre.y());
    if (label < 0 || truth < 0)
      continue;
    ++scored;
    right += drive_names[static_cast<std::size_t>(truth)] == names[static_cast<std::size_t>(label)] ? 1 : 0;
  }
  EXPECT_GT(scored, 200);
  EXPECT_GT(static_cast<double>(right) / scored, 0.7) << right << " of " << scored;
  // The map reaches from the start to the end of the drive.
  EXPECT_TRUE(map.isInside(campus.drive.frames.front().world_T_lidar.translation().head<2>()));
  EXPECT_TRUE(map.isInside(campus.drive.frames.back().world_T_lidar.translation().head<2>()));
}

TEST(SpatioTemporalPipeline, ObjectLayerUpdatesOnlyTheCellsWhoseCentreIsInABox)
{
  const CampusDrive& campus = CampusDrive::get();
  // Any object forest will do: the layer's geometry is under test, not the classes.
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  pcl_terrain::FeatureMatrix samples(60, 24);
  std::vector<int> labels;
  for (int i = 0; i < samples.rows(); ++i) {
    for (int f = 0; f < samples.cols(); ++f)
      samples(i, f) = uniform(rng);
    labels.push_back(i % 6);
  }
  pcl_terrain::ObjectClassifier objects(
      pcl_terrain::RandomForest::train(samples, labels, pcl_terrain::objectModelSchema(14)));
  SpatioTemporalPipeline pipeline(campus.config, TerrainClassifier(campus.lidar_forest), objects);

  // A hand-made scene: a flat world with a boxwood hedge block and a car beside the robot's path,
  // scanned from five poses 0.25 m apart with the simulator's rig.
  namespace sim = pcl_terrain::simulation;
  sim::World world = sim::World::flat();
  world.waypoints = {{0.0f, 0.0f}, {2.0f, 0.0f}};
  sim::Obstacle hedge;
  hedge.object_class = "boxwood";
  hedge.centre = {4.5f, 1.2f};
  hedge.size = {1.6f, 0.8f};
  hedge.yaw_rad = 0.4f;
  hedge.z_max_m = 0.9f;
  world.obstacles.push_back(hedge);
  sim::Obstacle car = hedge;
  car.object_class = "car";
  car.centre = {6.0f, -2.0f};
  car.size = {4.2f, 1.8f};
  car.yaw_rad = -0.2f;
  car.z_max_m = 1.4f;
  world.obstacles.push_back(car);
  world.finalize();
  const sim::LidarSimulator lidar(world, sim::LidarModel::angularGrid());
  const Eigen::Isometry3d robot_T_lidar = sim::SensorRig().robot_T_lidar;

  std::vector<pcl_terrain::Polygon2f> footprints; // every box of the drive, in the map frame
  std::vector<Eigen::VectorXf> distributions;
  // The object layer by hand: Eq. 6.4–6.6 on each footprint, in the same order.
  const pcl_terrain::TemporalFusion fusion({}, campus.lidar_forest.classCount(), 6);
  std::optional<TerrainMap> by_hand;
  for (int step = 0; step < 5; ++step) {
    Eigen::Isometry3d world_T_robot = Eigen::Isometry3d::Identity();
    world_T_robot.translation().x() = 0.25 * step;
    const Eigen::Isometry3d world_T_lidar = world_T_robot * robot_T_lidar;
    const auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(
        lidar.scan(world_T_lidar.cast<float>(), static_cast<std::uint32_t>(step + 1)).cloud);
    const auto result = pipeline.process(cloud, world_T_lidar, 0.125 * step);
    if (!by_hand)
      by_hand.emplace(pipeline.mapParameters(), world_T_lidar.translation().head<2>());
    ASSERT_TRUE(result.objects);
    EXPECT_GE(result.times.objects_ms, 0.0);
    for (std::size_t o = 0; o < result.objects->classes.size(); ++o) {
      pcl_terrain::Polygon2f footprint;
      for (const auto& corner : result.objects->detected.features.boxes[o].footprintIn(result.map_T_ground))
        footprint.push_back(corner.cast<float>());
      footprints.push_back(footprint);
      distributions.push_back(result.objects->probabilities.row(static_cast<Eigen::Index>(o)).transpose());
      fusion.updateObjects(*by_hand, footprint, distributions.back(), 0.125 * step);
    }
  }
  ASSERT_GE(footprints.size(), 5u);
  const TerrainMap& map = pipeline.map();
  EXPECT_EQ(map.parameters().object_class_names, pcl_terrain::objectClassNames());
  int inside = 0;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const TerrainMap::Position centre = map.position(*it);
    const bool in_a_box = std::any_of(footprints.begin(), footprints.end(), [&](const pcl_terrain::Polygon2f& footprint) {
      return pcl_terrain::pointInPolygon(footprint, static_cast<float>(centre.x()), static_cast<float>(centre.y()));
    });
    const auto cell = map.objectProbabilities().col(it.linearIndex());
    EXPECT_EQ(!in_a_box, cell.array().isNaN().all()) << centre.transpose();
    if (!in_a_box)
      continue;
    ++inside;
    TerrainMap::Index index;
    ASSERT_TRUE(by_hand->index(centre, index));
    EXPECT_TRUE(cell.isApprox(by_hand->objectProbabilities().col(by_hand->linearIndex(index)), 1e-5f))
        << centre.transpose();
  }
  EXPECT_GT(inside, 0); // the boxes are of the faces the LiDAR sees, so they are thin
}

TEST(SpatioTemporalPipeline, BadInputsThrow)
{
  const CampusDrive& campus = CampusDrive::get();
  SpatioTemporalPipeline pipeline(campus.config, TerrainClassifier(campus.lidar_forest));
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { pipeline.map(); }).find("no frame processed yet"), std::string::npos);
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = NAN;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { pipeline.process(campus.drive.frames[0].cloud, nan_pose, 0.0); })
                .find("map_T_sensor is not finite"),
            std::string::npos);
  EXPECT_FALSE(pipeline.hasMap());
  pcl_terrain::PipelineConfig config = campus.config;
  config.map.min_probability = 0.5f; // K = 2 classes at 0.5 leave nothing to rescale
  const std::string message =
      errorMessage<pcl_terrain::InvalidParameter>([&] { SpatioTemporalPipeline(config, TerrainClassifier(campus.lidar_forest)); });
  EXPECT_NE(message.find("map.min_probability = 0.5; expected in [0, 1/K = 0.5)"), std::string::npos) << message;
  config = campus.config;
  config.map.resolution = 0.0f;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { SpatioTemporalPipeline(config, TerrainClassifier(campus.lidar_forest)); })
                .find("map.resolution = 0; expected > 0"),
            std::string::npos);
}

} // namespace
