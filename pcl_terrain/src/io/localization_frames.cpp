// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/io/localization_frames.h>
#include <pcl_terrain/io/mapping_run.h>

#include <limits>

namespace pcl_terrain::io {

LocalizationFrameInput
localizationInputOf(const SourceFrame& frame)
{
  LocalizationFrameInput input;
  input.cloud = frame.cloud;
  input.image = frame.image;
  if (frame.camera)
    input.camera = *frame.camera;
  input.odometry = frame.odometry.value_or(Pose2d::Constant(std::numeric_limits<double>::quiet_NaN()));
  input.robot_T_lidar = frame.robot_T_lidar.value_or(Eigen::Isometry3d::Identity());
  if (frame.world_T_lidar)
    input.true_pose = planarPose(*frame.world_T_lidar * input.robot_T_lidar.inverse());
  return input;
}

std::vector<std::string>
localizeFrames(const FrameSource& source, LocalizationRun& run, const std::function<void(const LocalizationProgress&)>& progress)
{
  LocalizationProgress current;
  current.frames = source.size();
  const auto process = [&](std::size_t i, const SourceFrame& frame) {
    current.stamp_s = frame.stamp_s.value_or(static_cast<double>(i));
    run.process(localizationInputOf(frame));
  };
  const auto done = [&](std::size_t i, const std::string& error) {
    current.index = i;
    current.error = error;
    current.record = error.empty() ? &run.records().back() : nullptr;
    if (progress)
      progress(current);
  };
  return forEachFrame(source, process, done);
}

} // namespace pcl_terrain::io
