// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/mapping_run.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace pcl_terrain::io {

namespace {

namespace fs = std::filesystem;

/** The index in `to` of every name of `from`, no_class where `to` lacks it. */
std::vector<int>
classTable(const std::vector<std::string>& from, const std::vector<std::string>& to)
{
  std::vector<int> table(from.size(), no_class);
  for (std::size_t i = 0; i < from.size(); ++i) {
    const auto found = std::find(to.begin(), to.end(), from[i]);
    if (found != to.end())
      table[i] = static_cast<int>(found - to.begin());
  }
  return table;
}

void
writeProgressImage(const TerrainMap& map, const MappingRunOptions& options, std::size_t frames_done, float obstacle_height)
{
  std::ostringstream name;
  name << "map_" << std::setw(6) << std::setfill('0') << frames_done << ".png";
  writeMapImage(map, (fs::path(options.png_directory) / name.str()).string(), obstacle_height, options.png_pixels_per_cell);
}

} // namespace

Eigen::Isometry3d
mapPoseOf(const SourceFrame& frame, MapPoses poses)
{
  if (poses == MapPoses::odometry && frame.odometry && frame.robot_T_lidar) {
    const Eigen::Vector3d& odometry = *frame.odometry;
    Eigen::Isometry3d odom_T_robot = Eigen::Isometry3d::Identity();
    odom_T_robot.translation() = Eigen::Vector3d(odometry.x(), odometry.y(), 0.0);
    odom_T_robot.linear() = Eigen::AngleAxisd(odometry.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return odom_T_robot * *frame.robot_T_lidar;
  }
  if (!frame.world_T_lidar)
    PCL_TERRAIN_THROW(InvalidInput, frame.name << ": no " << (poses == MapPoses::odometry ? "odometry or " : "")
                                               << "true pose; expected a drive frame or a sequence with poses.txt");
  return *frame.world_T_lidar;
}

std::vector<int>
labelsInClasses(const SourceFrame& frame, const std::vector<std::string>& classes)
{
  const std::vector<int> table = classTable(frame.class_names, classes);
  std::vector<int> labels(frame.labels.size(), no_class);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int label = frame.labels[i];
    if (label >= 0 && static_cast<std::size_t>(label) < table.size())
      labels[i] = table[static_cast<std::size_t>(label)];
  }
  return labels;
}

std::vector<std::string>
forEachFrame(const FrameSource& source,
             const std::function<void(std::size_t, const SourceFrame&)>& process,
             const std::function<void(std::size_t, const std::string&)>& done)
{
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < source.size(); ++i) {
    std::string error;
    try {
      process(i, source.read(i));
    }
    catch (const InvalidInput& e) {
      error = e.message();
    }
    catch (const IoError& e) {
      error = e.message();
    }
    if (!error.empty())
      failures.push_back(source.name(i) + ": " + error);
    if (done)
      done(i, error);
  }
  return failures;
}

MappingRunSummary
mapFrames(const FrameSource& source, MappingSession& session, const MappingRunOptions& options)
{
  MappingRunSummary summary;
  summary.frames = source.size();
  const auto& classes = session.pipeline().mapParameters().class_names;
  const float obstacle_height = session.pipeline().elevation().parameters().obstacle_height;
  std::optional<SpatioTemporalFrame> result;
  bool labelled = false;
  const auto process = [&](std::size_t i, const SourceFrame& frame) {
    result.reset();
    labelled = false;
    if (!frame.continues_previous)
      session.startRun();
    const std::vector<int> labels = labelsInClasses(frame, classes);
    const bool has_labels = std::any_of(labels.begin(), labels.end(), [](int label) { return label != no_class; });
    result = session.process(frame.cloud, mapPoseOf(frame, options.poses), frame.stamp_s.value_or(static_cast<double>(i)),
                             has_labels ? labels : std::vector<int>(), frame.image, frame.camera ? *frame.camera : CameraModel());
    labelled = has_labels;
    ++summary.mapped;
    summary.labelled += labelled;
    summary.total_ms += result->times.total();
    summary.map_ms += result->times.map_ms;
    summary.elevation_ms += result->times.elevation_ms;
  };
  const auto done = [&](std::size_t i, const std::string& error) {
    const bool last = i + 1 == source.size();
    if (options.png_every > 0 && session.hasMap() && ((i + 1) % options.png_every == 0 || last)) {
      writeProgressImage(session.map(), options, i + 1, obstacle_height);
      ++summary.pngs;
    }
    if (!options.progress)
      return;
    MappingProgress progress;
    progress.index = i;
    progress.frames = source.size();
    progress.name = &source.name(i);
    progress.error = error;
    progress.labelled = error.empty() && labelled;
    progress.result = error.empty() && result ? &*result : nullptr;
    options.progress(progress);
  };
  summary.failures = forEachFrame(source, process, done);
  return summary;
}

MapScore
scoreMap(const TerrainMap& map, const std::vector<std::string>& inputs, const PointLabelTruth* point_truth, float obstacle_height)
{
  MapScore score;
  score.terrain = ConfusionMatrix(map.classCount());
  const bool all_drives = !inputs.empty() && std::all_of(inputs.begin(), inputs.end(), isDriveDirectory);
  if (all_drives) {
    const TerrainRaster raster = readTerrainRaster((fs::path(inputs.front()) / "terrain_map.yaml").string());
    const std::vector<int> table = classTable(raster.class_names, map.parameters().class_names);
    score.truth = "terrain raster of " + inputs.front();
    score.terrain = scoreTerrainMap(map, [&](const TerrainMap::Position& centre) {
      const int truth = raster.classAt(centre.x(), centre.y());
      return truth == no_class || static_cast<std::size_t>(truth) >= table.size() ? no_class : table[static_cast<std::size_t>(truth)];
    });
    if (const auto elevation = readDriveElevation(inputs.front()))
      score.elevation = scoreElevation(
          map, [&](const TerrainMap::Position& centre) { return elevation->heightAt(centre.x(), centre.y()); }, obstacle_height);
  }
  else if (point_truth != nullptr) {
    score.truth = "labelled points";
    score.terrain = scoreTerrainMap(map, [&](const TerrainMap::Position& centre) { return point_truth->classAt(centre); });
  }
  return score;
}

} // namespace pcl_terrain::io
