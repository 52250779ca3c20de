// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>

#include <string>

namespace pcl_terrain::io {

/** \brief A camera calibration as YAML in the drive format's `camera:` block (docs/simulation.md,
 * "Drive format"; the same block readDriveInfo() reads and Drive writes).
 * \details The text is a mapping with the one key `camera`, holding `width`, `height`, `fx`, `fy`,
 * `cx`, `cy`, `distortion` [k1, k2, p1, p2, k3] and, if `with_extrinsic`, `camera_T_lidar`
 * (`translation` [x, y, z] metres, `rotation_wxyz` unit quaternion), so that it can replace a
 * drive.yaml's `camera:` block as it stands. Without the extrinsic (an intrinsic calibration
 * alone) it is not a complete drive camera block.
 * \param[in] camera the calibration
 * \param[in] with_extrinsic whether to write camera_T_lidar
 * \param[in] comment written as `# ` lines above the mapping (may be empty or several lines)
 * \code
 * pcl_terrain::io::writeTextAtomically("camera.yaml", pcl_terrain::io::cameraYaml(camera, true, "calibrated 2026-12-17"));
 * const pcl_terrain::CameraModel same = pcl_terrain::io::readCameraYaml("camera.yaml");
 * \endcode
 * \ingroup io
 */
std::string
cameraYaml(const CameraModel& camera, bool with_extrinsic, const std::string& comment = "");

/** \brief Reads the `camera:` block of a cameraYaml() file or of a drive.yaml: the intrinsics and
 * distortion, and camera_T_lidar where present (identity otherwise).
 * \throws IoError if the file is missing, not a regular file or unreadable
 * \throws InvalidInput naming FILE:LINE for a missing or malformed key, a non-unit quaternion or
 * an invalid camera (CameraModel::validate())
 * \ingroup io
 */
CameraModel
readCameraYaml(const std::string& path);

} // namespace pcl_terrain::io
