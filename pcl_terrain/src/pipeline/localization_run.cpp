// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/localization/localization_observation.h>
#include <pcl_terrain/pipeline/frame_objects.h>
#include <pcl_terrain/pipeline/localization_run.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pcl_terrain {

namespace {

/** The filter's parameters with the τ of Eq. 6.9 the map's obstacles were marked with. */
MonteCarloLocalizationParameters
filterParameters(MonteCarloLocalizationParameters filter, const PipelineConfig& config)
{
  filter.weighting.obstacle_height = config.elevation.obstacle_height;
  return filter;
}

using Clock = std::chrono::steady_clock;

double
millisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** The labels the observation takes: the CRF's where it labelled a cell, else the cell-wise ones. */
std::vector<int>
observedLabels(const TerrainClassification& classification)
{
  std::vector<int> labels = classification.cellwise;
  for (std::size_t c = 0; c < classification.spatial.size(); ++c)
    if (classification.spatial[c] != no_class)
      labels[c] = classification.spatial[c];
  return labels;
}

/** Distance driven until the error stays below `bound` to the end, from frame `from` on; empty
 * if the last scored frame is not below it. */
std::optional<double>
settledAfter(const std::vector<LocalizationFrameRecord>& records, std::size_t from, double bound, bool odometry)
{
  std::optional<double> settled;
  for (std::size_t i = from; i < records.size(); ++i) {
    const double error = odometry ? records[i].odometry_error_m : records[i].error_m;
    if (error < 0.0)
      continue; // no truth
    if (error >= bound)
      settled.reset();
    else if (!settled)
      settled = records[i].distance_m - records[from].distance_m;
  }
  return settled;
}

LocalizationScore
scoreOf(const std::vector<LocalizationFrameRecord>& records, const LocalizationRunParameters& parameters, bool odometry)
{
  LocalizationScore score;
  int scored = 0, in_segment = 0, with_error = 0;
  double error_sum = 0.0;
  for (const LocalizationFrameRecord& record : records) {
    const double error = odometry ? record.odometry_error_m : record.error_m;
    if (error >= 0.0) {
      ++with_error;
      error_sum += error;
      score.final_position_error_m = error;
      score.max_position_error_m = std::max(score.max_position_error_m, error);
    }
    if (record.true_segment >= 0) {
      ++scored;
      in_segment += odometry ? record.odometry_in_true_segment : record.in_true_segment;
    }
  }
  score.mean_position_error_m = with_error > 0 ? error_sum / with_error : 0.0;
  score.segment_accuracy = scored > 0 ? static_cast<double>(in_segment) / scored : 0.0;
  score.success = scored > 0 && in_segment == scored;
  if (odometry)
    return score; // odometry has no belief that could converge or recover
  if (parameters.global && !parameters.initial_pose)
    score.converged_after_m = settledAfter(records, 0, parameters.converged_error_m, false);
  if (parameters.kidnap_at >= 0 && static_cast<std::size_t>(parameters.kidnap_at) < records.size())
    score.recovered_after_m =
        settledAfter(records, static_cast<std::size_t>(parameters.kidnap_at), parameters.converged_error_m, false);
  return score;
}

std::string
joined(const std::vector<std::string>& names)
{
  std::string text;
  for (const std::string& name : names)
    text += (text.empty() ? "" : ",") + name;
  return text;
}

void
requireSameClasses(const std::vector<std::string>& truth, const std::vector<std::string>& model)
{
  if (truth != model)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LocalizationRun] the true terrain map has "
                                        << truth.size() << " classes (" << joined(truth) << "); expected the model's "
                                        << model.size() << " (" << joined(model) << ")");
}

} // namespace

void
LocalizationRunParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::LocalizationRunParameters";
  filter.validate(prefix + "filter.");
  if (initial_pose && !initial_pose->allFinite())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << prefix << "initial_pose = (" << initial_pose->transpose()
                                            << "); expected a finite pose");
  if (initial_pose && global)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << prefix << "initial_pose and " << prefix
                                            << "global are both set; expected at most one start");
  check::atLeast(where, prefix + "kidnap_at", kidnap_at, -1);
  check::greater(where, prefix + "kidnap_distance_m", kidnap_distance_m, 0.0);
  check::greater(where, prefix + "converged_error_m", converged_error_m, 0.0);
  check::atLeast(where, prefix + "segment_tolerance_m", segment_tolerance_m, 0.0);
  if (!map_T_world.matrix().allFinite() || !world_T_odometry.matrix().allFinite())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << prefix << "map_T_world or " << prefix
                                            << "world_T_odometry is not finite; expected finite transforms");
}

LocalizationRun::LocalizationRun(const PipelineConfig& config,
                                 TerrainClassifier classifier,
                                 const TerrainMap& map,
                                 const std::optional<TerrainMap>& true_terrain,
                                 const LocalizationRunParameters& parameters,
                                 std::optional<ObjectClassifier> objects)
: parameters_((parameters.validate(), parameters))
, lidar_(config)
, classifier_(std::move(classifier))
, objects_(std::move(objects))
, filter_(map, classifier_.lidarForest().schema().class_names, filterParameters(parameters.filter, config),
          objects_ ? objects_->classNames() : std::vector<std::string>())
{
  lidar_.setFeatureSet(classifier_.lidarFeatureSet());
  if (true_terrain) {
    requireSameClasses(true_terrain->parameters().class_names, classifier_.lidarForest().schema().class_names);
    segments_.emplace(*true_terrain);
  }
  if (parameters_.global)
    filter_.initializeGlobally();
  else if (parameters_.initial_pose)
    filter_.initializeAround(*parameters_.initial_pose);
}

LocalizationFrameRecord
LocalizationRun::process(const LocalizationFrameInput& frame)
{
  const Clock::time_point start = Clock::now();
  const LidarGridFrame lidar = lidar_.process(frame.cloud);
  return localize(frame, lidar, classifier_.classify(lidar, frame.image, frame.camera), start);
}

LocalizationFrameRecord
LocalizationRun::process(const LocalizationFrameInput& frame,
                         const LidarGridFrame& lidar,
                         const TerrainClassification& classification)
{
  return localize(frame, lidar, classification, Clock::now());
}

LocalizationFrameRecord
LocalizationRun::localize(const LocalizationFrameInput& frame,
                          const LidarGridFrame& lidar,
                          const TerrainClassification& classification,
                          Clock::time_point start)
{
  if (!frame.odometry.allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LocalizationRun::process] frame " << records_.size() << ": odometry = ("
                                        << frame.odometry.transpose() << "); expected a finite pose");
  LocalizationFrameRecord record;
  record.frame = static_cast<int>(records_.size());
  const Eigen::Isometry3d robot_T_ground = frame.robot_T_lidar * lidar.grid.groundFromSensor().inverse().cast<double>();
  std::vector<int> object_labels;
  if (objects_) {
    const ClassifiedObjects objects = classifyObjects(lidar, *objects_);
    record.objects = static_cast<int>(objects.classes.size());
    object_labels = objectLabelsOfCells(lidar.grid, objects);
  }
  const LocalizationObservation observation =
      makeLocalizationObservation(lidar.grid, observedLabels(classification), robot_T_ground, object_labels);
  record.labelled_cells = static_cast<int>(observation.terrain_cells.cols());
  record.occupied_cells = static_cast<int>(observation.occupied_cells.cols());
  record.object_cells = static_cast<int>(observation.object_cells.cols());

  if (records_.empty() && !parameters_.global && !parameters_.initial_pose) {
    if (!frame.true_pose)
      PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::LocalizationRun::process] the first frame has no true pose; "
                                      "expected an initial pose or a global start");
    filter_.initializeAround(poseOfIsometry(parameters_.map_T_world * isometryOfPose(*frame.true_pose)));
  }
  if (record.frame == parameters_.kidnap_at) {
    kidnap();
    record.kidnapped = true;
  }
  const Clock::time_point filter_start = Clock::now();
  record.result = filter_.update(frame.odometry, observation);
  filter_ms_ += millisecondsSince(filter_start);

  record.estimate_in_world = poseOfIsometry(parameters_.map_T_world.inverse() * isometryOfPose(record.result.pose));
  record.odometry_in_world = poseOfIsometry(parameters_.world_T_odometry * isometryOfPose(frame.odometry));
  record.true_pose = frame.true_pose;
  const Pose2d& travelled = frame.true_pose ? *frame.true_pose : record.odometry_in_world;
  if (!records_.empty()) {
    const LocalizationFrameRecord& previous = records_.back();
    const Pose2d& before = previous.true_pose ? *previous.true_pose : previous.odometry_in_world;
    record.distance_m = previous.distance_m + (travelled.head<2>() - before.head<2>()).norm();
  }
  score(record);
  total_ms_ += millisecondsSince(start);
  records_.push_back(record);
  return record;
}

void
LocalizationRun::score(LocalizationFrameRecord& record) const
{
  if (!record.true_pose)
    return;
  const Eigen::Vector2d truth = record.true_pose->head<2>();
  record.error_m = (record.estimate_in_world.head<2>() - truth).norm();
  record.odometry_error_m = (record.odometry_in_world.head<2>() - truth).norm();
  if (!segments_)
    return;
  const double tolerance = parameters_.segment_tolerance_m;
  record.true_segment = segments_->segmentAt(truth);
  record.estimated_segment = segments_->segmentAt(record.estimate_in_world.head<2>());
  record.odometry_segment = segments_->segmentAt(record.odometry_in_world.head<2>());
  record.in_true_segment = segments_->isNear(record.estimate_in_world.head<2>(), record.true_segment, tolerance);
  record.odometry_in_true_segment = segments_->isNear(record.odometry_in_world.head<2>(), record.true_segment, tolerance);
}

void
LocalizationRun::kidnap()
{
  if (records_.empty() || records_.back().distance_m < parameters_.kidnap_distance_m)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::LocalizationRun] kidnap_at = "
                                        << parameters_.kidnap_at << ": driven " << (records_.empty() ? 0.0 : records_.back().distance_m)
                                        << " m by then; expected at least kidnap_distance_m = "
                                        << parameters_.kidnap_distance_m << " m to carry the belief back along");
  const double target = records_.back().distance_m - parameters_.kidnap_distance_m;
  const auto back = std::find_if(records_.rbegin(), records_.rend(),
                                 [target](const LocalizationFrameRecord& record) { return record.distance_m <= target; });
  filter_.displace(isometryOfPose(back->result.pose) * isometryOfPose(records_.back().result.pose).inverse());
}

LocalizationSummary
LocalizationRun::summary() const
{
  LocalizationSummary summary;
  summary.frames = static_cast<int>(records_.size());
  for (const LocalizationFrameRecord& record : records_) {
    summary.scored_frames += record.true_segment >= 0;
    summary.objects += record.objects;
    summary.object_cells += record.object_cells;
    summary.frames_with_object_cells += record.object_cells > 0;
  }
  summary.distance_m = records_.empty() ? 0.0 : records_.back().distance_m;
  summary.filter = scoreOf(records_, parameters_, false);
  summary.odometry = scoreOf(records_, parameters_, true);
  summary.mean_frame_ms = records_.empty() ? 0.0 : total_ms_ / static_cast<double>(records_.size());
  summary.mean_filter_ms = records_.empty() ? 0.0 : filter_ms_ / static_cast<double>(records_.size());
  return summary;
}

Eigen::Isometry2d
isometryOfPose(const Pose2d& pose)
{
  Eigen::Isometry2d transform = Eigen::Isometry2d::Identity();
  transform.translation() = pose.head<2>();
  transform.linear() = Eigen::Rotation2Dd(pose.z()).toRotationMatrix();
  return transform;
}

Pose2d
poseOfIsometry(const Eigen::Isometry2d& transform)
{
  return Pose2d(transform.translation().x(), transform.translation().y(),
                std::atan2(transform.linear()(1, 0), transform.linear()(0, 0)));
}

Pose2d
planarPose(const Eigen::Isometry3d& pose)
{
  return Pose2d(pose.translation().x(), pose.translation().y(), std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)));
}

Eigen::Isometry2d
localizationMapInWorld(const Pose2d& first_odometry, const Pose2d& first_true_pose)
{
  return isometryOfPose(first_odometry) * isometryOfPose(first_true_pose).inverse();
}

} // namespace pcl_terrain
