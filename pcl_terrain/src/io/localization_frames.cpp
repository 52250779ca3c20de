// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/io/localization_frames.h>
#include <pcl_terrain/io/mapping_run.h>

#include <algorithm>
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

std::string
localizationCsvHeader()
{
  return "frame,stamp_s,distance_m,map_x,map_y,map_yaw,x,y,yaw,cov_xx,cov_xy,cov_xyaw,cov_yy,cov_yyaw,cov_yawyaw,"
         "estimate_weight,particles,effective_sample_size,injected,true_x,true_y,true_yaw,error_m,"
         "odometry_x,odometry_y,odometry_yaw,odometry_error_m,true_segment,estimated_segment,odometry_segment,"
         "in_true_segment,odometry_in_true_segment,kidnapped,labelled_cells,occupied_cells,objects,object_cells\n";
}

void
writeLocalizationCsvRow(std::ostream& out, const LocalizationFrameRecord& record, double stamp_s)
{
  const LocalizationResult& r = record.result;
  const Eigen::Matrix3d& c = r.covariance;
  out << record.frame << ',' << stamp_s << ',' << record.distance_m << ',' << r.pose.x() << ',' << r.pose.y() << ','
      << r.pose.z() << ',' << record.estimate_in_world.x() << ',' << record.estimate_in_world.y() << ','
      << record.estimate_in_world.z() << ',' << c(0, 0) << ',' << c(0, 1) << ',' << c(0, 2) << ',' << c(1, 1) << ','
      << c(1, 2) << ',' << c(2, 2) << ',' << r.estimate_weight << ',' << r.particles << ',' << r.effective_sample_size
      << ',' << r.injected << ',';
  if (record.true_pose)
    out << record.true_pose->x() << ',' << record.true_pose->y() << ',' << record.true_pose->z() << ',' << record.error_m;
  else
    out << ",,,";
  out << ',' << record.odometry_in_world.x() << ',' << record.odometry_in_world.y() << ',' << record.odometry_in_world.z()
      << ',';
  if (record.true_pose)
    out << record.odometry_error_m;
  out << ',' << record.true_segment << ',' << record.estimated_segment << ',' << record.odometry_segment << ','
      << record.in_true_segment << ',' << record.odometry_in_true_segment << ',' << record.kidnapped << ','
      << record.labelled_cells << ',' << record.occupied_cells << ',' << record.objects << ',' << record.object_cells << '\n';
}

OdometryDrift
odometryDrift(const DriveInfo& info)
{
  OdometryDrift drift;
  double sum = 0.0;
  for (const DriveFrameRecord& record : info.frames) {
    drift.final_m = (record.odometry.head<2>() - record.world_T_robot.translation().head<2>()).norm();
    sum += drift.final_m;
    drift.max_m = std::max(drift.max_m, drift.final_m);
  }
  drift.mean_m = info.frames.empty() ? 0.0 : sum / static_cast<double>(info.frames.size());
  return drift;
}

} // namespace pcl_terrain::io
