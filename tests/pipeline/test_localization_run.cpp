// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// LocalizationRun on the bundled campus drive: mapped by SpatioTemporalPipeline at its true poses,
// then localized frame by frame; every score is recomputed here from the drive's own records.
#include <pcl_terrain/io/terrain_raster_map.h>
#include <pcl_terrain/pipeline/localization_run.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include "campus_drive.h"
#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using pcl_terrain::LocalizationFrameInput;
using pcl_terrain::LocalizationFrameRecord;
using pcl_terrain::LocalizationRun;
using pcl_terrain::LocalizationRunParameters;
using pcl_terrain::Pose2d;
using pcl_terrain::TerrainClassifier;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::CampusDrive;
using pcl_terrain_test::errorMessage;

TerrainMap
mapOfTheDrive(const CampusDrive& campus)
{
  pcl_terrain::SpatioTemporalPipeline pipeline(campus.config, TerrainClassifier(campus.lidar_forest));
  for (const auto& frame : campus.drive.frames)
    pipeline.process(frame.cloud, frame.world_T_lidar, frame.record.stamp_s);
  return pipeline.map();
}

LocalizationFrameInput
inputOf(const CampusDrive& campus, std::size_t i)
{
  const auto& frame = campus.drive.frames[i];
  LocalizationFrameInput input;
  input.cloud = frame.cloud;
  input.odometry = frame.record.odometry;
  input.true_pose = pcl_terrain::planarPose(frame.record.world_T_robot);
  input.robot_T_lidar = campus.drive.info.calibration.robot_T_lidar;
  return input;
}

/** The first frame whose robot stands on the map (the map starts at the first frame's grid, ahead
 * of the robot). */
std::size_t
firstFrameOnTheMap(const CampusDrive& campus)
{
  const TerrainMap map = mapOfTheDrive(campus);
  std::size_t i = 0;
  while (!map.isInside(campus.drive.frames[i].record.world_T_robot.translation().head<2>()))
    ++i;
  return i;
}

LocalizationRun
runOf(const CampusDrive& campus, const LocalizationRunParameters& parameters)
{
  const TerrainMap map = mapOfTheDrive(campus);
  const auto classes = campus.lidar_forest.schema().class_names;
  return LocalizationRun(campus.config, TerrainClassifier(campus.lidar_forest), map,
                         pcl_terrain::io::terrainMapOfRaster(campus.drive.terrain_map, classes, map.resolution()), parameters);
}

TEST(LocalizationRun, ScoresEveryFrameAgainstTheDrivesTruth)
{
  const CampusDrive& campus = CampusDrive::get();
  LocalizationRunParameters parameters;
  parameters.filter.particles = 500;
  LocalizationRun run = runOf(campus, parameters);
  const std::size_t first = firstFrameOnTheMap(campus);
  const std::size_t frames = campus.drive.frames.size() - first;
  ASSERT_GT(frames, 30u);
  double odometry_sum = 0.0, distance = 0.0;
  for (std::size_t i = first; i < campus.drive.frames.size(); ++i) {
    const LocalizationFrameRecord record = run.process(inputOf(campus, i));
    const auto& truth = campus.drive.frames[i].record;
    const Eigen::Vector2d true_xy = truth.world_T_robot.translation().head<2>();
    if (i > first)
      distance += (true_xy - campus.drive.frames[i - 1].record.world_T_robot.translation().head<2>()).norm();
    // Both odometry frames are the world at the first frame: map_T_world = world_T_odometry = I.
    EXPECT_NEAR(record.error_m, (record.result.pose.head<2>() - true_xy).norm(), 1e-9);
    EXPECT_NEAR(record.odometry_error_m, (truth.odometry.head<2>() - true_xy).norm(), 1e-9);
    EXPECT_NEAR(record.distance_m, distance, 1e-9);
    EXPECT_EQ(record.frame, static_cast<int>(i - first));
    EXPECT_GT(record.labelled_cells, 0);
    odometry_sum += record.odometry_error_m;
  }
  const pcl_terrain::LocalizationSummary summary = run.summary();
  EXPECT_EQ(summary.frames, static_cast<int>(frames));
  EXPECT_NEAR(summary.odometry.mean_position_error_m, odometry_sum / frames, 1e-9);
  EXPECT_NEAR(summary.distance_m, distance, 1e-9);
  int in_segment = 0, scored = 0;
  double worst = 0.0;
  for (const LocalizationFrameRecord& record : run.records()) {
    scored += record.true_segment >= 0;
    in_segment += record.true_segment >= 0 && record.in_true_segment;
    worst = std::max(worst, record.error_m);
  }
  EXPECT_EQ(summary.scored_frames, scored);
  EXPECT_GT(scored, static_cast<int>(frames) / 2);
  EXPECT_DOUBLE_EQ(summary.filter.segment_accuracy, static_cast<double>(in_segment) / scored);
  EXPECT_EQ(summary.filter.success, in_segment == scored);
  EXPECT_DOUBLE_EQ(summary.filter.max_position_error_m, worst);
  EXPECT_DOUBLE_EQ(summary.filter.final_position_error_m, run.records().back().error_m);
  // Started at the true pose on a map of its own drive: it stays close.
  EXPECT_LT(summary.filter.mean_position_error_m, 0.5);
  EXPECT_FALSE(summary.filter.converged_after_m.has_value());
  EXPECT_FALSE(summary.filter.recovered_after_m.has_value());
}

TEST(LocalizationRun, KidnappingCarriesTheBeliefBackAlongTheTrack)
{
  const CampusDrive& campus = CampusDrive::get();
  LocalizationRunParameters parameters;
  parameters.filter.particles = 500;
  parameters.filter.alpha_slow = 0.0; // no recovery: the belief stays where it was carried
  parameters.kidnap_at = 30;
  parameters.kidnap_distance_m = 2.0;
  LocalizationRun run = runOf(campus, parameters);
  for (std::size_t i = firstFrameOnTheMap(campus); i < campus.drive.frames.size(); ++i)
    run.process(inputOf(campus, i));
  const auto& records = run.records();
  ASSERT_TRUE(records[30].kidnapped);
  EXPECT_FALSE(records[29].kidnapped);
  // About 2 m back (the odometry step of frame 30 and the estimate's noise on top).
  EXPECT_LT(records[29].error_m, 0.5);
  EXPECT_GT(records[30].error_m, 1.2);
  const pcl_terrain::LocalizationSummary summary = run.summary();
  // Recovered exactly when the run ends below the bound.
  EXPECT_EQ(summary.filter.recovered_after_m.has_value(), records.back().error_m < parameters.converged_error_m);
}

TEST(LocalizationRun, SettledDistancesComeFromTheLastFrameAboveTheBound)
{
  const CampusDrive& campus = CampusDrive::get();
  LocalizationRunParameters parameters;
  parameters.filter.particles = 2000;
  parameters.global = true;
  LocalizationRun run = runOf(campus, parameters);
  for (std::size_t i = firstFrameOnTheMap(campus); i < campus.drive.frames.size(); ++i)
    run.process(inputOf(campus, i));
  // The oracle: the distance of the first frame after the last one at or above 1 m.
  std::optional<double> expected;
  for (const LocalizationFrameRecord& record : run.records())
    if (record.error_m >= 1.0)
      expected.reset();
    else if (!expected)
      expected = record.distance_m;
  EXPECT_EQ(run.summary().filter.converged_after_m, expected);
  EXPECT_FALSE(run.summary().odometry.converged_after_m.has_value());
}

TEST(LocalizationRun, BadParametersAndInputsAreNamed)
{
  const CampusDrive& campus = CampusDrive::get();
  LocalizationRunParameters both;
  both.global = true;
  both.initial_pose = Pose2d(0.0, 0.0, 0.0);
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([&] { both.validate(); }),
            "[pcl_terrain::LocalizationRunParameters] initial_pose and global are both set; expected at most one start");
  LocalizationRunParameters tolerance;
  tolerance.segment_tolerance_m = -1.0;
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([&] { tolerance.validate("run."); }),
            "[pcl_terrain::LocalizationRunParameters] run.segment_tolerance_m = -1; expected >= 0");
  LocalizationRunParameters early;
  early.kidnap_at = 3;
  LocalizationRun run = runOf(campus, early);
  const std::size_t first = firstFrameOnTheMap(campus);
  for (std::size_t i = first; i < first + 3; ++i)
    run.process(inputOf(campus, i));
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { run.process(inputOf(campus, first + 3)); })
                .find("[pcl_terrain::LocalizationRun] kidnap_at = 3: driven "),
            std::string::npos);
  LocalizationFrameInput nan = inputOf(campus, first + 4);
  nan.odometry.x() = std::nan("");
  const std::string message = errorMessage<pcl_terrain::InvalidInput>([&] { run.process(nan); });
  EXPECT_EQ(message.find("[pcl_terrain::LocalizationRun::process] frame 3: odometry = (       nan "), 0u) << message;
  EXPECT_NE(message.find("); expected a finite pose"), std::string::npos) << message;
  EXPECT_EQ(run.records().size(), 3u);
}

TEST(LocalizationRun, MapInWorldFromTheFirstFrame)
{
  // Odometry (1, 2, 90°) at the true pose (5, 0, 0): the map frame is the world turned by 90°
  // about the true start and moved; the true start is the first odometry pose in it.
  const Eigen::Isometry2d map_T_world = pcl_terrain::localizationMapInWorld(Pose2d(1.0, 2.0, M_PI / 2.0), Pose2d(5.0, 0.0, 0.0));
  const Pose2d start = pcl_terrain::poseOfIsometry(map_T_world * pcl_terrain::isometryOfPose(Pose2d(5.0, 0.0, 0.0)));
  EXPECT_NEAR((start - Pose2d(1.0, 2.0, M_PI / 2.0)).norm(), 0.0, 1e-12);
  // One metre ahead of the true start in the world (x) is one metre ahead in the map (y).
  EXPECT_NEAR((map_T_world * Eigen::Vector2d(6.0, 0.0) - Eigen::Vector2d(1.0, 3.0)).norm(), 0.0, 1e-12);
}

} // namespace
