// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/camera/camera_model.h>
#include <pcl_terrain/common/error.h>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace {

pcl_terrain::CameraModel
distortedCamera()
{
  pcl_terrain::CameraModel camera;
  camera.fx = 530.0;
  camera.fy = 528.0;
  camera.cx = 322.0;
  camera.cy = 241.0;
  camera.distortion = {-0.28, 0.09, 0.001, -0.0005, -0.012};
  return camera;
}

TEST(CameraModel, ProjectionEqualsOpenCvProjectPoints)
{
  const auto camera = distortedCamera();
  std::mt19937 rng{42};
  std::uniform_real_distribution<double> lateral(-1.0, 1.0), depth(1.0, 6.0);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i)
    points.emplace_back(lateral(rng), lateral(rng) * 0.7, depth(rng));
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k,
                    std::vector<double>(camera.distortion.begin(), camera.distortion.end()), expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = camera.projectCamera({points[i].x, points[i].y, points[i].z});
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x(), expected[i].x, 1e-9);
    EXPECT_NEAR(pixel->y(), expected[i].y, 1e-9);
  }
}

TEST(CameraModel, ProjectCameraLineEqualsProjectCameraPointByPoint)
{
  const auto camera = distortedCamera();
  // A line from behind the camera (z = −0.5) through the view and out of the image on the right.
  const Eigen::Vector3d start(-2.0, 0.3, -0.5), step(0.011, -0.0007, 0.0123);
  constexpr int count = 400;
  std::vector<float> u(count), v(count);
  std::vector<std::uint8_t> inside(count);
  camera.projectCameraLine(start, step, count, u.data(), v.data(), inside.data());
  int behind = 0, in_image = 0;
  for (int i = 0; i < count; ++i) {
    const auto pixel = camera.projectCamera(start + i * step);
    if (!pixel) {
      ++behind;
      EXPECT_EQ(u[i], -1.0f) << i;
      EXPECT_EQ(v[i], -1.0f) << i;
      EXPECT_EQ(inside[i], 0) << i;
      continue;
    }
    EXPECT_EQ(u[i], static_cast<float>(pixel->x())) << i; // the same arithmetic, bit for bit
    EXPECT_EQ(v[i], static_cast<float>(pixel->y())) << i;
    const bool centre_in_image = pixel->x() >= -0.5 && pixel->y() >= -0.5 && pixel->x() < camera.width - 0.5 &&
                                 pixel->y() < camera.height - 0.5;
    EXPECT_EQ(inside[i], centre_in_image ? 255 : 0) << i;
    in_image += centre_in_image;
  }
  EXPECT_EQ(behind, 41); // z = −0.5 + 0.0123 i > 0 from i = 41 on
  EXPECT_GT(in_image, 0);
  EXPECT_LT(in_image, count - behind); // and some in front but outside the image
}

TEST(CameraModel, PixelRayInvertsProjection)
{
  const auto camera = distortedCamera();
  for (int v = 0; v < camera.height; v += 40)
    for (int u = 0; u < camera.width; u += 40) {
      const Eigen::Vector3d ray = camera.pixelRay({u, v});
      EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
      const auto back = camera.projectCamera(3.0 * ray);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x(), u, 1e-6) << u << "," << v;
      EXPECT_NEAR(back->y(), v, 1e-6) << u << "," << v;
    }
}

TEST(CameraModel, LidarPointsGoThroughTheExtrinsic)
{
  pcl_terrain::CameraModel camera; // no distortion
  // LiDAR x forward, y left, z up → camera z forward, x right, y down; camera 0.1 m above.
  Eigen::Matrix3d camera_R_lidar;
  camera_R_lidar << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  camera.camera_T_lidar.linear() = camera_R_lidar;
  camera.camera_T_lidar.translation() = camera_R_lidar * Eigen::Vector3d(0, 0, -0.1);
  const auto centre = camera.projectLidar({2.0, 0.0, 0.1});
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR(centre->x(), camera.cx, 1e-9);
  EXPECT_NEAR(centre->y(), camera.cy, 1e-9);
  // 1 m to the left at 2 m → u = cx − fx / 2.
  EXPECT_NEAR(camera.projectLidar({2.0, 1.0, 0.1})->x(), camera.cx - camera.fx / 2.0, 1e-9);
  EXPECT_FALSE(camera.projectLidar({-1.0, 0.0, 0.0}).has_value()); // behind the camera
  EXPECT_TRUE(camera.inImage(*centre));
  EXPECT_FALSE(camera.inImage({-0.5, 10.0}));
}

TEST(CameraModel, InvalidIntrinsicsAreRejectedByName)
{
  auto camera = distortedCamera();
  camera.fx = 0.0;
  try {
    camera.validate("camera.");
    FAIL();
  }
  catch (const pcl_terrain::InvalidParameter& e) {
    EXPECT_EQ(e.parameter(), "camera.fx");
  }
}

} // namespace
