// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include "campus_drive.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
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
