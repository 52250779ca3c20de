// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/features/lidar_context_features.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <chrono>

namespace pcl_terrain {

namespace {
/** Runs `stage` and adds its duration to `milliseconds`. */
template <typename Stage>
void
timed(double& milliseconds, Stage&& stage)
{
  const auto start = std::chrono::steady_clock::now();
  stage();
  milliseconds += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

const PipelineConfig&
validated(const PipelineConfig& config)
{
  config.validate();
  return config;
}
} // namespace

LidarGridPipeline::LidarGridPipeline(const PipelineConfig& config)
: config_(validated(config)), ground_tracker_(config.ground)
{
  invalid_filter_.setRemoveZeroIntensity(config_.filter.remove_zero_intensity);
  invalid_filter_.setKeepOrganized(true);
  outlier_filter_.setRadiusSearch(config_.filter.radius);
  outlier_filter_.setMinNeighborsInRadius(config_.filter.min_neighbours);
  grid_builder_.setGeometry(config_.grid.geometry);
  grid_builder_.setObstacleHeight(config_.grid.obstacle_height);
  grid_builder_.setMinPoints(config_.grid.min_points);
}

void
LidarGridPipeline::reset()
{
  ground_tracker_.reset();
}

LidarGridFrame
LidarGridPipeline::process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud)
{
  LidarGridFrame frame;
  frame.input_points = cloud->size();
  frame.valid = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();

  // Invalid returns become NaN in place, so that the outlier filter never counts them as
  // neighbours and every later index still addresses the sensor's pixel.
  timed(frame.times.filter_ms, [&] {
    invalid_filter_.setInputCloud(cloud);
    invalid_filter_.filter(*frame.valid);
    frame.valid_points = frame.valid->size() - invalid_filter_.getRemovedIndices()->size();
    outlier_filter_.setInputCloud(frame.valid);
    outlier_filter_.filter(frame.kept);
  });
  const auto kept = pcl::make_shared<const pcl::Indices>(frame.kept);

  timed(frame.times.ground_ms, [&] {
    ground_tracker_.setInputCloud(frame.valid);
    ground_tracker_.setIndices(kept);
    ground_tracker_.segment(frame.ground);
  });
  timed(frame.times.grid_ms, [&] {
    grid_builder_.setInputCloud(frame.valid);
    grid_builder_.setIndices(kept);
    grid_builder_.setGroundTransform(frame.ground.ground_T_sensor);
    grid_builder_.compute(frame.grid);
  });
  timed(frame.times.features_ms, [&] {
    feature_extractor_.setInputCloud(frame.valid);
    feature_extractor_.setTerrainGrid(frame.grid);
    feature_extractor_.compute(frame.features);
  });
  return frame;
}

FeatureMatrix
lidarFeatureMatrix(const LidarGridFrame& frame, const LidarFeatureSet& set)
{
  // A second extraction only for a frame of a pipeline set up for other intensities.
  const bool reuse = frame.features.normalized_intensity == set.normalized_intensity;
  LidarCellFeatures extracted;
  if (!reuse) {
    LidarFeatureExtractor<pcl::PointXYZI> extractor;
    extractor.setIntensityNormalization(set.normalized_intensity);
    extractor.setInputCloud(frame.valid);
    extractor.setTerrainGrid(frame.grid);
    extractor.compute(extracted);
  }
  const LidarCellFeatures& cell = reuse ? frame.features : extracted;
  if (!set.context && !set.wide_context)
    return cell.values;
  LidarContextExtractor extractor;
  FeatureMatrix context, wide;
  extractor.compute(frame.grid, cell, context);
  FeatureMatrix out(cell.values.rows(), lidar_feature_count + lidar_context_feature_count +
                                            (set.wide_context ? lidar_wide_context_feature_count : 0));
  out.leftCols(lidar_feature_count) = cell.values;
  out.middleCols(lidar_feature_count, lidar_context_feature_count) = context;
  if (set.wide_context) {
    extractor.computeWide(frame.grid, cell, wide);
    out.rightCols(lidar_wide_context_feature_count) = wide;
  }
  return out;
}

} // namespace pcl_terrain
