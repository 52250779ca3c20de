// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/camera/camera_model.h>

namespace pcl_terrain_test {

/** \brief A pinhole camera without distortion, principal point at the image centre. */
inline pcl_terrain::CameraModel
pinholeCamera(int width, int height, double focal_px)
{
  pcl_terrain::CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = focal_px;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

} // namespace pcl_terrain_test
