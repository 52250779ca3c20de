// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/camera_yaml.h>

#include "yaml_blocks.h"
#include "yaml_reading.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace pcl_terrain::io {

void
emitTransform(YAML::Emitter& out, const char* key, const Eigen::Isometry3d& transform)
{
  const Eigen::Quaterniond q(transform.linear());
  const Eigen::Vector3d t = transform.translation();
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "translation" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.x() << t.y() << t.z()
      << YAML::EndSeq;
  out << YAML::Key << "rotation_wxyz" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y()
      << q.z() << YAML::EndSeq;
  out << YAML::EndMap;
}

Eigen::Isometry3d
readTransform(const YAML::Node& map, const char* key, const std::string& file)
{
  const YAML::Node node = required(map, key, file);
  const auto t = get<std::vector<double>>(node, "translation", file, "a list of 3 numbers");
  const auto q = get<std::vector<double>>(node, "rotation_wxyz", file, "a list of 4 numbers");
  if (t.size() != 3 || q.size() != 4)
    PCL_TERRAIN_THROW(InvalidInput, where(file, node) << ": '" << key
                                                      << "' needs translation (3 numbers) and rotation_wxyz (4)");
  if (!std::all_of(t.begin(), t.end(), [](double v) { return std::isfinite(v); }) ||
      !std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); }))
    PCL_TERRAIN_THROW(InvalidInput, where(file, node) << ": '" << key << "' holds a NaN or infinite value; expected finite numbers");
  const Eigen::Quaterniond quaternion(q[0], q[1], q[2], q[3]);
  if (std::abs(quaternion.norm() - 1.0) > 1e-3)
    PCL_TERRAIN_THROW(InvalidInput, where(file, node) << ": '" << key << "' rotation is not a unit quaternion");
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = quaternion.normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return transform;
}

void
emitCameraBlock(YAML::Emitter& out, const CameraModel& camera, bool with_extrinsic)
{
  out << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << camera.width;
  out << YAML::Key << "height" << YAML::Value << camera.height;
  out << YAML::Key << "fx" << YAML::Value << camera.fx;
  out << YAML::Key << "fy" << YAML::Value << camera.fy;
  out << YAML::Key << "cx" << YAML::Value << camera.cx;
  out << YAML::Key << "cy" << YAML::Value << camera.cy;
  out << YAML::Key << "distortion" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double d : camera.distortion)
    out << d;
  out << YAML::EndSeq;
  if (with_extrinsic)
    emitTransform(out, "camera_T_lidar", camera.camera_T_lidar);
  out << YAML::EndMap;
}

CameraModel
readCameraBlock(const YAML::Node& camera, const std::string& file, bool require_extrinsic)
{
  if (!camera.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, where(file, camera) << ": 'camera' is not a mapping; expected width, height, fx, fy, cx, cy, distortion");
  requireKnownKeys(camera, {"width", "height", "fx", "fy", "cx", "cy", "distortion", "camera_T_lidar"}, file);
  CameraModel model;
  model.width = get<int>(camera, "width", file, "an integer");
  model.height = get<int>(camera, "height", file, "an integer");
  model.fx = get<double>(camera, "fx", file, "a number");
  model.fy = get<double>(camera, "fy", file, "a number");
  model.cx = get<double>(camera, "cx", file, "a number");
  model.cy = get<double>(camera, "cy", file, "a number");
  const auto distortion = get<std::vector<double>>(camera, "distortion", file, "a list of 5 numbers");
  if (distortion.size() != 5)
    PCL_TERRAIN_THROW(InvalidInput, where(file, camera["distortion"]) << ": distortion has " << distortion.size()
                                                                      << " values; expected 5 (k1 k2 p1 p2 k3)");
  std::copy(distortion.begin(), distortion.end(), model.distortion.begin());
  if (require_extrinsic || camera["camera_T_lidar"])
    model.camera_T_lidar = readTransform(camera, "camera_T_lidar", file);
  try {
    model.validate("camera.");
  }
  catch (const InvalidParameter& e) {
    PCL_TERRAIN_THROW(InvalidInput, where(file, camera) << ": " << e.message());
  }
  return model;
}

std::string
cameraYaml(const CameraModel& camera, bool with_extrinsic, const std::string& comment)
{
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap << YAML::Key << "camera" << YAML::Value;
  emitCameraBlock(out, camera, with_extrinsic);
  out << YAML::EndMap;
  std::ostringstream text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

CameraModel
readCameraYaml(const std::string& path)
{
  const YAML::Node root = loadYaml(path);
  const YAML::Node camera = root.IsMap() ? root["camera"] : YAML::Node();
  if (!camera || !camera.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, path << ": no camera: mapping (expected the output of pcl_terrain calibrate or a drive.yaml)");
  return readCameraBlock(camera, path, false);
}

} // namespace pcl_terrain::io
