// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <gtest/gtest.h>

#include <limits>

namespace {

using pcl_terrain::LidarGridFrame;
using pcl_terrain::LidarGridPipeline;
using pcl_terrain::PipelineConfig;
namespace simulation = pcl_terrain::simulation;
using Cloud = pcl::PointCloud<pcl::PointXYZI>;

PipelineConfig
mountedConfig(const simulation::AngularScanOptions& scan)
{
  PipelineConfig config;
  config.ground.mounting = scan.mounting;
  return config;
}

TEST(LidarGridPipeline, FindsTheTrueGroundAndKeepsIndicesAligned)
{
  const simulation::AngularScanOptions scan;
  const simulation::SyntheticFrame truth = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  LidarGridPipeline pipeline(mountedConfig(scan));
  const LidarGridFrame frame = pipeline.process(pcl::make_shared<Cloud>(truth.cloud));

  EXPECT_EQ(frame.input_points, truth.cloud.size());
  EXPECT_EQ(frame.valid->width, truth.cloud.width); // organization kept
  EXPECT_NEAR(frame.ground.plane.distance, scan.mounting.height_m, 0.02);
  const Eigen::Vector3f true_normal = -(truth.ground_T_sensor.linear().row(2).transpose());
  EXPECT_GT(frame.ground.plane.normal.dot(true_normal), std::cos(1.0 * M_PI / 180.0));

  // Every kept point addresses the same pixel as in the input.
  for (const auto index : frame.kept)
    EXPECT_EQ(frame.valid->at(index).x, truth.cloud[index].x);

  // Invalid returns (intensity 0) never survive, and cells get mostly their true classes.
  for (const auto index : frame.kept)
    EXPECT_GT(truth.cloud[index].intensity, 0.0f);
  const auto cells = pcl_terrain::majorityCellLabels(frame.grid, truth.labels, 6);
  int obstacle_cells = 0, obstacle_labelled = 0;
  for (int c = 0; c < frame.grid.size(); ++c)
    if (frame.grid.isObstacle(c)) {
      ++obstacle_cells;
      obstacle_labelled += cells[static_cast<std::size_t>(c)] == 5;
    }
  EXPECT_GT(obstacle_cells, 0);
  EXPECT_GE(obstacle_labelled, obstacle_cells * 8 / 10);
  EXPECT_EQ(frame.features.cells.size(), static_cast<std::size_t>(frame.features.values.rows()));
}

TEST(LidarFeatureMatrix, EachSetExtendsOrRecomputesTheFramesOwnFeatures)
{
  const simulation::AngularScanOptions scan;
  const simulation::SyntheticFrame truth = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  LidarGridPipeline pipeline(mountedConfig(scan));
  const LidarGridFrame frame = pipeline.process(pcl::make_shared<Cloud>(truth.cloud));
  const auto rows = frame.features.values.rows();
  ASSERT_GT(rows, 20);
  const pcl_terrain::FeatureMatrix own(frame.features.values);
  EXPECT_EQ(pcl_terrain::lidarFeatureMatrix(frame, {}), own);
  const pcl_terrain::FeatureMatrix context = pcl_terrain::lidarFeatureMatrix(frame, {false, true});
  ASSERT_EQ(context.rows(), rows);
  ASSERT_EQ(context.cols(), 27);
  EXPECT_EQ(pcl_terrain::FeatureMatrix(context.leftCols(11)), own);
  EXPECT_TRUE(context.allFinite());
  // Normalized: heights and geometry as before, intensities not.
  const pcl_terrain::FeatureMatrix normalized = pcl_terrain::lidarFeatureMatrix(frame, {true, false});
  ASSERT_EQ(normalized.cols(), 11);
  for (const char* name : {"h_max", "h_sigma", "distance", "incidence_angle", "n_points"})
    EXPECT_EQ(normalized.col(pcl_terrain::lidarFeatureColumn(name)), own.col(pcl_terrain::lidarFeatureColumn(name))) << name;
  EXPECT_NE(normalized.col(pcl_terrain::lidarFeatureColumn("i_mean")), own.col(pcl_terrain::lidarFeatureColumn("i_mean")));
  const pcl_terrain::FeatureMatrix both = pcl_terrain::lidarFeatureMatrix(frame, {true, true});
  EXPECT_EQ(pcl_terrain::FeatureMatrix(both.leftCols(11)), normalized);
}

TEST(LidarGridPipeline, ExtractsANormalizedSetOnceWhenTheSetIsGivenUpFront)
{
  const simulation::AngularScanOptions scan;
  const simulation::SyntheticFrame truth = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  const auto cloud = pcl::make_shared<Cloud>(truth.cloud);
  const pcl_terrain::LidarFeatureSet normalized_set{true, true};
  const LidarGridFrame raw = LidarGridPipeline(mountedConfig(scan)).process(cloud);
  LidarGridPipeline pipeline(mountedConfig(scan));
  pipeline.setFeatureSet(normalized_set);
  LidarGridFrame normalized = pipeline.process(cloud);
  ASSERT_FALSE(raw.features.normalized_intensity);
  ASSERT_TRUE(normalized.features.normalized_intensity);
  // The pipeline's own features are those a second extraction on a raw frame gives.
  EXPECT_EQ(pcl_terrain::FeatureMatrix(normalized.features.values), pcl_terrain::lidarFeatureMatrix(raw, {true, false}));
  const pcl_terrain::FeatureMatrix expected = pcl_terrain::lidarFeatureMatrix(raw, normalized_set);
  // No second extraction: without the cloud, which an extraction would need and throw for, the
  // set's matrix is still complete and the same.
  normalized.valid.reset();
  EXPECT_EQ(pcl_terrain::lidarFeatureMatrix(normalized, normalized_set), expected);
  // A frame of other intensities than the set's is extracted again, so the result never depends on
  // how the pipeline was set up (a fresh pipeline: the tracked ground plane would move the heights).
  LidarGridPipeline fresh(mountedConfig(scan));
  fresh.setFeatureSet(normalized_set);
  normalized = fresh.process(cloud);
  EXPECT_EQ(pcl_terrain::lidarFeatureMatrix(normalized, {}), pcl_terrain::FeatureMatrix(raw.features.values));
}

TEST(LidarFeatureMatrix, TheWideSetAppendsFiveColumnsToTheContextSet)
{
  const simulation::AngularScanOptions scan;
  const simulation::SyntheticFrame truth = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  const LidarGridFrame frame = LidarGridPipeline(mountedConfig(scan)).process(pcl::make_shared<Cloud>(truth.cloud));
  const pcl_terrain::FeatureMatrix context = pcl_terrain::lidarFeatureMatrix(frame, {false, true});
  const pcl_terrain::FeatureMatrix wide = pcl_terrain::lidarFeatureMatrix(frame, {false, true, true});
  ASSERT_EQ(wide.cols(), 32);
  EXPECT_EQ(pcl_terrain::FeatureMatrix(wide.leftCols(27)), context);
  EXPECT_TRUE(wide.allFinite());
}

TEST(LidarGridPipeline, EmptyAndAllInvalidCloudsGiveEmptyGrids)
{
  LidarGridPipeline pipeline;
  const LidarGridFrame empty = pipeline.process(pcl::make_shared<Cloud>());
  EXPECT_EQ(empty.kept.size(), 0u);
  EXPECT_TRUE(empty.features.cells.empty());

  Cloud invalid(29, 59);
  for (auto& p : invalid) {
    p.getVector3fMap() = Eigen::Vector3f(1.0f, 0.0f, -0.5f);
    p.intensity = 0.0f;
  }
  const LidarGridFrame none = pipeline.process(pcl::make_shared<Cloud>(invalid));
  EXPECT_EQ(none.valid_points, 0u);
  EXPECT_TRUE(none.features.cells.empty());
  EXPECT_FALSE(none.ground.fitted);
}

TEST(LidarGridPipeline, NanAndInfCoordinatesAreInvalidReturns)
{
  const simulation::AngularScanOptions scan;
  simulation::SyntheticFrame truth = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  const std::size_t poisoned = truth.cloud.size() / 2;
  truth.cloud[poisoned].x = std::numeric_limits<float>::infinity();
  truth.cloud[poisoned + 1].z = std::numeric_limits<float>::quiet_NaN();
  truth.cloud[poisoned].intensity = truth.cloud[poisoned + 1].intensity = 0.5f;
  LidarGridPipeline pipeline(mountedConfig(scan));
  const LidarGridFrame frame = pipeline.process(pcl::make_shared<Cloud>(truth.cloud));
  for (const auto index : frame.kept) {
    EXPECT_NE(static_cast<std::size_t>(index), poisoned);
    EXPECT_NE(static_cast<std::size_t>(index), poisoned + 1);
  }
  EXPECT_NEAR(frame.ground.plane.distance, scan.mounting.height_m, 0.02);
}

TEST(LidarGridPipeline, TracksTheGroundAcrossFramesUntilReset)
{
  simulation::AngularScanOptions scan;
  LidarGridPipeline pipeline; // no mounting: the first frame is fitted unrestricted
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    scan.seed = seed;
    const auto frame = pipeline.process(
        pcl::make_shared<Cloud>(simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan).cloud));
    EXPECT_TRUE(frame.ground.reference_updated);
    EXPECT_NEAR(frame.ground.plane.distance, 0.5, 0.02);
  }
  // Points only: no plane, but the tracked reference carries the frame.
  Cloud line;
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZI p;
    p.getVector3fMap() = Eigen::Vector3f(1.0f + 0.01f * i, 0.0f, 0.0f);
    p.intensity = 0.5f;
    line.push_back(p);
  }
  const auto carried = pipeline.process(pcl::make_shared<Cloud>(line));
  EXPECT_FALSE(carried.ground.reference_updated);
  EXPECT_NEAR(carried.ground.plane.distance, 0.5, 0.02);
  pipeline.reset();
  EXPECT_THROW(pipeline.process(pcl::make_shared<Cloud>(line)), pcl_terrain::InvalidInput);
}

TEST(LidarGridPipeline, RejectsAnInvalidConfig)
{
  PipelineConfig config;
  config.grid.geometry.cell_size = 0.0f;
  EXPECT_THROW(LidarGridPipeline{config}, pcl_terrain::InvalidParameter);
}

} // namespace
