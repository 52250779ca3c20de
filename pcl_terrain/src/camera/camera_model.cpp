// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/common/parameter_check.h>

#include <algorithm>

namespace pcl_terrain {

namespace {
/** Normalized coordinates → distorted normalized coordinates (OpenCV's model). */
Eigen::Vector2d
distort(const Eigen::Vector2d& xy, const std::array<double, 5>& d)
{
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  return {x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x),
          y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y};
}
} // namespace

void
CameraModel::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::CameraModel";
  check::atLeast(where, prefix + "width", width, 1);
  check::atLeast(where, prefix + "height", height, 1);
  check::greater(where, prefix + "fx", fx, 0.0);
  check::greater(where, prefix + "fy", fy, 0.0);
  for (std::size_t i = 0; i < distortion.size(); ++i)
    if (!std::isfinite(distortion[i]))
      check::detail::fail(where, prefix + "distortion[" + std::to_string(i) + "]", distortion[i], "a finite number");
}

std::optional<Eigen::Vector2d>
CameraModel::projectCamera(const Eigen::Vector3d& point_camera) const
{
  if (!(point_camera.z() > 0.0))
    return std::nullopt;
  const Eigen::Vector2d distorted = distort(point_camera.head<2>() / point_camera.z(), distortion);
  return Eigen::Vector2d(fx * distorted.x() + cx, fy * distorted.y() + cy);
}

void
CameraModel::projectCameraLine(const Eigen::Vector3d& start,
                               const Eigen::Vector3d& step,
                               int count,
                               float* u,
                               float* v,
                               std::uint8_t* inside) const
{
  // In blocks: first the pixels of a block in plain double arithmetic, which the compiler
  // vectorizes across points (a point behind the camera divides by z <= 0 into a value dropped
  // below), then the outputs chosen from them.
  constexpr int block = 64;
  double pixel_u[block], pixel_v[block], depth[block];
  for (int first = 0; first < count; first += block) {
    const int n = std::min(block, count - first);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d point = start + (first + j) * step;
      const Eigen::Vector2d distorted = distort(point.head<2>() / point.z(), distortion);
      pixel_u[j] = fx * distorted.x() + cx;
      pixel_v[j] = fy * distorted.y() + cy;
      depth[j] = point.z();
    }
    for (int j = 0; j < n; ++j) {
      const bool in_front = depth[j] > 0.0;
      u[first + j] = in_front ? static_cast<float>(pixel_u[j]) : -1.0f;
      v[first + j] = in_front ? static_cast<float>(pixel_v[j]) : -1.0f;
      inside[first + j] = in_front && pixel_u[j] >= -0.5 && pixel_v[j] >= -0.5 && pixel_u[j] < width - 0.5 &&
                                  pixel_v[j] < height - 0.5
                              ? 255
                              : 0;
    }
  }
}

std::optional<Eigen::Vector2d>
CameraModel::projectLidar(const Eigen::Vector3d& point_lidar) const
{
  return projectCamera(camera_T_lidar * point_lidar);
}

Eigen::Vector3d
CameraModel::pixelRay(const Eigen::Vector2d& pixel) const
{
  const Eigen::Vector2d distorted((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  // Fixed-point iteration as in OpenCV's undistortPoints, run to convergence: strong barrel
  // distortion converges slowly in the image corners.
  Eigen::Vector2d xy = distorted;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2d step = distorted - distort(xy, distortion);
    xy += step;
    if (step.squaredNorm() < 1e-26)
      break;
  }
  return Eigen::Vector3d(xy.x(), xy.y(), 1.0).normalized();
}

} // namespace pcl_terrain
