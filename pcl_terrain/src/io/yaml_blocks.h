// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The YAML blocks that several io files share: a rigid transform and the camera calibration
// (the `camera:` block of drive.yaml and of a calibration file). Implemented in camera_yaml.cpp.

#include <pcl_terrain/camera/camera_model.h>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include <string>

namespace pcl_terrain::io {

/** Writes `key: {translation: [x, y, z], rotation_wxyz: [w, x, y, z]}`. */
void
emitTransform(YAML::Emitter& out, const char* key, const Eigen::Isometry3d& transform);

/** Reads what emitTransform() writes under `key` of `map`.
 * \throws InvalidInput naming FILE:LINE for a missing key, wrong lengths, a NaN or a non-unit quaternion */
Eigen::Isometry3d
readTransform(const YAML::Node& map, const char* key, const std::string& file);

/** Writes the camera mapping (intrinsics, distortion and, if `with_extrinsic`, camera_T_lidar) as a value. */
void
emitCameraBlock(YAML::Emitter& out, const CameraModel& camera, bool with_extrinsic);

/** Reads a camera mapping; camera_T_lidar must be there if `require_extrinsic`, else it is
 * identity when absent.
 * \throws InvalidInput naming FILE:LINE for a missing or malformed key or an invalid camera */
CameraModel
readCameraBlock(const YAML::Node& camera, const std::string& file, bool require_extrinsic);

} // namespace pcl_terrain::io
