// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/calibration/calibration_yaml.h>
#include <pcl_terrain/common/error.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>
#include <vector>

namespace pcl_terrain {

std::string
calibrationYaml(const CameraModel& camera, bool with_extrinsic, const std::string& comment)
{
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  out << YAML::BeginMap << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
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
  if (with_extrinsic) {
    const Eigen::Quaterniond q(camera.camera_T_lidar.linear());
    const Eigen::Vector3d t = camera.camera_T_lidar.translation();
    out << YAML::Key << "camera_T_lidar" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "translation" << YAML::Value << YAML::Flow << YAML::BeginSeq << t.x() << t.y() << t.z()
        << YAML::EndSeq;
    out << YAML::Key << "rotation_wxyz" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y()
        << q.z() << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  std::ostringstream text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

namespace {

template <typename T>
T
value(const YAML::Node& map, const char* key, const std::string& path)
{
  const YAML::Node node = map[key];
  if (!node)
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << map.Mark().line + 1 << ": '" << key << "' is missing");
  try {
    return node.as<T>();
  }
  catch (const YAML::Exception&) {
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << node.Mark().line + 1 << ": '" << key << "' is malformed");
  }
}

} // namespace

CameraModel
readCalibrationYaml(const std::string& path)
{
  if (!std::filesystem::is_regular_file(path))
    PCL_TERRAIN_THROW(IoError, path << ": no such calibration file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << e.mark.line + 1 << ": " << e.msg);
  }
  const YAML::Node camera = root["camera"];
  if (!camera || !camera.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, path << ": no camera: mapping (expected the output of pcl_terrain calibrate or a drive.yaml)");
  CameraModel model;
  model.width = value<int>(camera, "width", path);
  model.height = value<int>(camera, "height", path);
  model.fx = value<double>(camera, "fx", path);
  model.fy = value<double>(camera, "fy", path);
  model.cx = value<double>(camera, "cx", path);
  model.cy = value<double>(camera, "cy", path);
  const auto distortion = value<std::vector<double>>(camera, "distortion", path);
  if (distortion.size() != 5)
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << camera["distortion"].Mark().line + 1 << ": camera.distortion has "
                                         << distortion.size() << " values; expected 5 (k1, k2, p1, p2, k3)");
  std::copy(distortion.begin(), distortion.end(), model.distortion.begin());
  if (const YAML::Node extrinsic = camera["camera_T_lidar"]) {
    const auto t = value<std::vector<double>>(extrinsic, "translation", path);
    const auto q = value<std::vector<double>>(extrinsic, "rotation_wxyz", path);
    if (t.size() != 3 || q.size() != 4)
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << extrinsic.Mark().line + 1
                                           << ": camera_T_lidar needs translation (3 numbers) and rotation_wxyz (4)");
    model.camera_T_lidar.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    model.camera_T_lidar.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  try {
    model.validate("camera.");
  }
  catch (const InvalidParameter& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ": " << e.message());
  }
  return model;
}

} // namespace pcl_terrain
