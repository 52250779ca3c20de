// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/pipeline/frame_objects.h>
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include <chrono>

namespace pcl_terrain {

namespace {

/** Runs `stage` and returns its duration, milliseconds. */
template <typename Stage>
double
timed(Stage&& stage)
{
  const auto start = std::chrono::steady_clock::now();
  stage();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

TerrainMapParameters
mapParametersOf(const PipelineConfig& config, const TerrainClassifier& classifier,
                const std::optional<ObjectClassifier>& objects)
{
  config.validate();
  TerrainMapParameters parameters;
  parameters.class_names = classifier.lidarForest().schema().class_names;
  if (objects)
    parameters.object_class_names = objects->classNames();
  parameters.resolution = config.map.resolution;
  parameters.max_cells = static_cast<std::size_t>(config.map.max_cells);
  parameters.validate("map.");
  return parameters;
}

TemporalFusionParameters
fusionParametersOf(const PipelineConfig& config, const TerrainMapParameters& map)
{
  TemporalFusionParameters parameters;
  parameters.min_probability = config.map.min_probability;
  // named as the config key
  parameters.validate(static_cast<int>(map.class_names.size()), static_cast<int>(map.object_class_names.size()), "map.");
  return parameters;
}

} // namespace

SpatioTemporalPipeline::SpatioTemporalPipeline(const PipelineConfig& config,
                                               TerrainClassifier classifier,
                                               std::optional<ObjectClassifier> objects)
: lidar_(config)
, classifier_(std::move(classifier))
, map_parameters_(mapParametersOf(config, classifier_, objects))
, projector_(config.map.centre_point ? ProjectionMethod::centre_point : ProjectionMethod::clipped_area)
, fusion_(fusionParametersOf(config, map_parameters_), static_cast<int>(map_parameters_.class_names.size()),
          static_cast<int>(map_parameters_.object_class_names.size()))
, elevation_(config.elevation)
, objects_(std::move(objects))
{
  lidar_.setFeatureSet(classifier_.lidarFeatureSet());
}

SpatioTemporalFrame
SpatioTemporalPipeline::process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
                                const Eigen::Isometry3d& map_T_sensor,
                                double stamp_s,
                                const cv::Mat& image,
                                const CameraModel& camera)
{
  if (!map_T_sensor.matrix().allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::SpatioTemporalPipeline::process] map_T_sensor is not finite");
  SpatioTemporalFrame result;
  result.lidar = lidar_.process(cloud);
  result.times.lidar = result.lidar.times;
  TerrainClassification& classification = result.classification;
  classification = classifier_.classifyLidar(result.lidar);
  result.times.forest_ms = classification.lidar_ms;
  if (classifier_.usesImage()) {
    classifier_.addCamera(result.lidar, image, camera, classification);
    result.times.camera_ms = classification.camera_ms;
  }
  if (classifier_.hasSpatialModel()) {
    classifier_.refineSpatially(result.lidar, classification);
    result.times.crf_ms = classification.crf_ms;
  }

  if (!map_)
    map_.emplace(map_parameters_, map_T_sensor.translation().head<2>());
  const TerrainGrid& grid = result.lidar.grid;
  result.map_T_ground = map_T_sensor * grid.groundFromSensor().inverse().cast<double>();
  const std::vector<bool> classified = mappedCells(classification);
  const ProbabilityMatrix& entered =
      classifier_.hasSpatialModel() ? classification.spatial_probabilities : classification.probabilities.values;
  result.times.map_ms = timed([&] {
    result.observation = projector_.project(grid.geometry(), result.map_T_ground, entered, classified, *map_);
    fusion_.update(*map_, result.observation, stamp_s);
  });
  result.times.elevation_ms = timed([&] {
    elevation_.update(*map_, gridPointsInMap(result.lidar, map_T_sensor), result.lidar.ground.height_variance, stamp_s);
  });
  if (objects_)
    result.times.objects_ms = timed([&] {
      result.objects = classifyObjects(result.lidar, *objects_);
      const auto& boxes = result.objects->detected.features.boxes;
      for (std::size_t o = 0; o < boxes.size(); ++o) {
        Polygon2f footprint;
        for (const Eigen::Vector2d& corner : boxes[o].footprintIn(result.map_T_ground))
          footprint.push_back(corner.cast<float>());
        fusion_.updateObjects(*map_, footprint,
                              result.objects->probabilities.row(static_cast<Eigen::Index>(o)).transpose(), stamp_s);
      }
    });
  return result;
}

const TerrainMap&
SpatioTemporalPipeline::map() const
{
  if (!map_)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::SpatioTemporalPipeline::map] no frame processed yet; expected a map "
                                    "after the first process()");
  return *map_;
}

TerrainMap&
SpatioTemporalPipeline::map()
{
  return const_cast<TerrainMap&>(static_cast<const SpatioTemporalPipeline&>(*this).map());
}

void
SpatioTemporalPipeline::reset()
{
  lidar_.reset();
  map_.reset();
}

void
SpatioTemporalPipeline::resetGroundPlane()
{
  lidar_.reset();
}

std::vector<bool>
mappedCells(const TerrainClassification& classification)
{
  std::vector<bool> mapped(classification.cellwise.size());
  for (std::size_t c = 0; c < mapped.size(); ++c)
    mapped[c] = classification.cellwise[c] != no_class;
  return mapped;
}

Eigen::Matrix3Xf
gridPointsInMap(const LidarGridFrame& frame, const Eigen::Isometry3d& map_T_sensor)
{
  const TerrainGrid& grid = frame.grid;
  std::size_t count = 0;
  for (int c = 0; c < grid.size(); ++c)
    count += static_cast<std::size_t>(grid.pointCount(c));
  Eigen::Matrix3Xf points(3, static_cast<Eigen::Index>(count));
  Eigen::Index column = 0;
  for (int c = 0; c < grid.size(); ++c) {
    const auto indices = grid.pointIndices(c);
    const auto heights = grid.pointHeights(c);
    for (std::size_t k = 0; k < indices.size(); ++k, ++column) {
      const auto& point = (*frame.valid)[static_cast<std::size_t>(indices.begin()[k])];
      const Eigen::Vector3d in_map = map_T_sensor * point.getVector3fMap().cast<double>();
      points.col(column) << static_cast<float>(in_map.x()), static_cast<float>(in_map.y()), heights.begin()[k];
    }
  }
  return points;
}

} // namespace pcl_terrain
