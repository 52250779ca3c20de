// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace pcl_terrain {

/** \brief A pinhole camera with OpenCV's radial–tangential distortion and its pose relative to
 * the LiDAR (§3.2.1, §4.5).
 * \details Camera frame as in OpenCV: x right, y down, z along the optical axis, metres. A point
 * p_c = (x, y, z) with z > 0 projects to (u, v) = (fx·x'' + cx, fy·y'' + cy), where (x'', y'') are
 * the normalized coordinates (x/z, y/z) distorted by k1, k2, k3 (radial) and p1, p2 (tangential)
 * exactly as cv::projectPoints does. `camera_T_lidar` takes LiDAR-frame points (x forward,
 * y left, z up) into the camera frame.
 * \ingroup camera
 */
struct CameraModel {
  int width{640};   ///< image width, pixels
  int height{480};  ///< image height, pixels
  double fx{525.0}; ///< focal length along u, pixels
  double fy{525.0}; ///< focal length along v, pixels
  double cx{319.5}; ///< principal point u, pixels
  double cy{239.5}; ///< principal point v, pixels
  /** \brief OpenCV's (k1, k2, p1, p2, k3). */
  std::array<double, 5> distortion{{0.0, 0.0, 0.0, 0.0, 0.0}};
  /** \brief LiDAR → camera transform. */
  Eigen::Isometry3d camera_T_lidar{Eigen::Isometry3d::Identity()};

  /** \brief Throws InvalidParameter naming the first invalid field (prefix + name). */
  void
  validate(const std::string& prefix = "") const;

  /** \brief Pixel of a camera-frame point; nullopt behind the camera (z <= 0). The pixel may lie
   * outside the image. */
  std::optional<Eigen::Vector2d>
  projectCamera(const Eigen::Vector3d& point_camera) const;

  /** \brief projectCamera() of the camera-frame points start + i · step, i = 0 … count − 1, with
   * the same arithmetic, in one loop without a call per point (a ground view projects some
   * 350 000 points a frame).
   * \param[out] u, v the pixel of each point as float; −1 behind the camera
   * \param[out] inside 255 where the point is in front and its pixel centre lies in the image,
   *   [−½, width − ½) × [−½, height − ½); 0 elsewhere */
  void
  projectCameraLine(const Eigen::Vector3d& start,
                    const Eigen::Vector3d& step,
                    int count,
                    float* u,
                    float* v,
                    std::uint8_t* inside) const;

  /** \brief Pixel of a LiDAR-frame point (camera_T_lidar, then projectCamera()). */
  std::optional<Eigen::Vector2d>
  projectLidar(const Eigen::Vector3d& point_lidar) const;

  /** \brief Unit ray in the camera frame through pixel (u, v): the inverse of projectCamera(),
   * undistorting by fixed-point iteration as cv::undistortPoints does, run to convergence
   * (re-projects to within 1e-6 px over a 640 × 480 image with strong barrel distortion). */
  Eigen::Vector3d
  pixelRay(const Eigen::Vector2d& pixel) const;

  /** \brief Whether a pixel lies inside the image, [0, width) × [0, height). */
  bool
  inImage(const Eigen::Vector2d& pixel) const
  {
    return pixel.x() >= 0.0 && pixel.y() >= 0.0 && pixel.x() < width && pixel.y() < height;
  }
};

} // namespace pcl_terrain
