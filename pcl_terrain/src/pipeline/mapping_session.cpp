// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/pipeline/mapping_session.h>

namespace pcl_terrain {

namespace {

/** The class of the map cell under a map-frame position, or no_class outside or without data. */
int
mapClassAt(const TerrainMap& map, const TerrainMap::Position& position)
{
  TerrainMap::Index index;
  return map.index(position, index) ? map.mostProbableClass(map.linearIndex(index)) : no_class;
}

} // namespace

MappingSession::MappingSession(const PipelineConfig& config,
                               TerrainClassifier classifier,
                               const MappingSessionParameters& parameters,
                               std::optional<ObjectClassifier> objects)
: parameters_(parameters), pipeline_(config, std::move(classifier), std::move(objects))
{
  if (parameters_.compare_methods && !pipeline_.classifier().hasSpatialModel())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::MappingSession] compare_methods needs a classifier with a spatial "
                                        "model (the spatial and spatio-temporal methods run the CRF); got none");
  if (parameters_.compare_methods)
    methods_.emplace(static_cast<int>(pipeline_.mapParameters().class_names.size()));
}

SpatioTemporalFrame
MappingSession::process(const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud,
                        const Eigen::Isometry3d& map_T_sensor,
                        double stamp_s,
                        const std::vector<int>& labels,
                        const cv::Mat& image,
                        const CameraModel& camera)
{
  if (!labels.empty() && cloud && labels.size() != cloud->size())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MappingSession::process] " << labels.size() << " labels for "
                                                                             << cloud->size() << " points; expected one per point or none");
  SpatioTemporalFrame frame = pipeline_.process(cloud, map_T_sensor, stamp_s, image, camera);
  const TerrainMap& map = pipeline_.map();
  if (parameters_.compare_methods) {
    // Aligned with the main map: the same first centre, and growth moves both by whole cells.
    if (!temporal_map_)
      temporal_map_.emplace(pipeline_.mapParameters(), map_T_sensor.translation().head<2>());
    const MapObservation seen = pipeline_.projector().project(frame.lidar.grid.geometry(), frame.map_T_ground,
                                                              frame.classification.probabilities.values,
                                                              mappedCells(frame.classification), *temporal_map_);
    pipeline_.fusion().update(*temporal_map_, seen, stamp_s);
  }
  if (parameters_.collect_point_truth && !point_truth_)
    point_truth_.emplace(map.classCount(), map.resolution(), map.origin());
  if (!labels.empty())
    score(frame, map_T_sensor, labels);
  return frame;
}

void
MappingSession::score(const SpatioTemporalFrame& frame, const Eigen::Isometry3d& map_T_sensor, const std::vector<int>& labels)
{
  const TerrainMap& map = pipeline_.map();
  if (point_truth_) {
    // Invalid returns are NaN in `valid` and are skipped by add().
    const auto& points = *frame.lidar.valid;
    Eigen::Matrix2Xd positions(2, static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      positions.col(static_cast<Eigen::Index>(i)) = (map_T_sensor * points[i].getVector3fMap().cast<double>()).head<2>();
    point_truth_->add(positions, labels);
  }
  if (methods_)
    methods_->add(frame.lidar.grid, frame.map_T_ground, majorityCellLabels(frame.lidar.grid, labels, map.classCount()),
                  frame.classification, *temporal_map_, map);
}

Eigen::Matrix<double, 4, Eigen::Dynamic>
MethodConfusions::perClassRates() const
{
  const std::array<const ConfusionMatrix*, 4> methods{&cellwise, &spatial, &temporal, &spatio_temporal};
  const auto classes = static_cast<int>(cellwise.counts().rows());
  Eigen::Matrix<double, 4, Eigen::Dynamic> rates(4, classes);
  for (int m = 0; m < 4; ++m)
    for (int k = 0; k < classes; ++k)
      rates(m, k) = methods[static_cast<std::size_t>(m)]->truePositiveRate(k);
  return rates;
}

void
MethodConfusions::add(const TerrainGrid& grid,
                      const Eigen::Isometry3d& map_T_ground,
                      const std::vector<int>& truth,
                      const TerrainClassification& classification,
                      const TerrainMap& temporal_map,
                      const TerrainMap& spatio_temporal_map)
{
  const std::vector<int>& spatial_labels = classification.spatial.empty() ? classification.cellwise : classification.spatial;
  const auto cells = static_cast<std::size_t>(grid.size());
  if (truth.size() != cells || classification.cellwise.size() != cells || spatial_labels.size() != cells)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MethodConfusions::add] " << truth.size() << " true, "
                                        << classification.cellwise.size() << " cell-wise and " << spatial_labels.size()
                                        << " spatial labels for a grid of " << cells << " cells; expected one per cell");
  for (int c = 0; c < grid.size(); ++c) {
    const auto cell = static_cast<std::size_t>(c);
    const int cellwise_label = classification.cellwise[cell];
    if (cellwise_label == no_class || truth[cell] == no_class)
      continue;
    const TerrainMap::Position centre = (map_T_ground * grid.cellCentre(c).cast<double>()).head<2>();
    const int temporal_label = mapClassAt(temporal_map, centre), spatio_temporal_label = mapClassAt(spatio_temporal_map, centre);
    if (temporal_label == no_class || spatio_temporal_label == no_class)
      continue;
    cellwise.add(truth[cell], cellwise_label);
    spatial.add(truth[cell], spatial_labels[cell]);
    temporal.add(truth[cell], temporal_label);
    spatio_temporal.add(truth[cell], spatio_temporal_label);
  }
  ++frames;
}

void
MappingSession::startRun()
{
  pipeline_.resetGroundPlane();
}

TerrainMap&
MappingSession::temporalMap()
{
  if (!temporal_map_)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MappingSession::temporalMap] no temporal map: expected compare_methods "
                                    "and a processed frame");
  return *temporal_map_;
}

const MethodConfusions&
MappingSession::methodConfusions() const
{
  if (!methods_)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MappingSession::methodConfusions] methods are compared only with "
                                    "compare_methods");
  return *methods_;
}

const PointLabelTruth&
MappingSession::pointTruth() const
{
  if (!point_truth_)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::MappingSession::pointTruth] no point truth: expected "
                                    "collect_point_truth and a processed frame");
  return *point_truth_;
}

} // namespace pcl_terrain
