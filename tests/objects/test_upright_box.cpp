// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/objects/upright_box.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using pcl_terrain::UprightBox;
using pcl_terrain::fitUprightBox;

constexpr float pi = 3.14159265358979f;

// Points on a regular 21 × 7 grid over a length × width rectangle (edges included) turned by
// yaw about its centre, heights rising to `top`.
std::vector<Eigen::Vector3f>
rotatedRectangle(const Eigen::Vector2f& centre, float yaw, float length, float width, float top)
{
  const Eigen::Rotation2Df rotation(yaw);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 6; ++j) {
      const Eigen::Vector2f local(length * (i / 20.0f - 0.5f), width * (j / 6.0f - 0.5f));
      const Eigen::Vector2f xy = centre + rotation * local;
      points.emplace_back(xy.x(), xy.y(), 0.2f + (top - 0.2f) * static_cast<float>(i * 7 + j) / 146.0f);
    }
  return points;
}

TEST(UprightBox, FitsRotatedRectanglesExactly)
{
  for (const float yaw : {0.0f, 0.5f, -1.2f, 1.5f, 2.0f, -2.9f}) {
    const Eigen::Vector2f centre(3.0f, -1.0f);
    const UprightBox box = fitUprightBox(rotatedRectangle(centre, yaw, 2.0f, 0.6f, 1.2f));
    // The length axis has no sign: the yaw comes back folded into (−π/2, π/2].
    float expected_yaw = yaw;
    while (expected_yaw > pi / 2)
      expected_yaw -= pi;
    while (expected_yaw <= -pi / 2)
      expected_yaw += pi;
    EXPECT_NEAR(box.yaw_rad, expected_yaw, 1e-5f) << "yaw " << yaw;
    EXPECT_NEAR(box.centre.x(), 3.0f, 1e-5f);
    EXPECT_NEAR(box.centre.y(), -1.0f, 1e-5f);
    EXPECT_NEAR(box.length_m, 2.0f, 1e-5f);
    EXPECT_NEAR(box.width_m, 0.6f, 1e-5f);
    EXPECT_FLOAT_EQ(box.height_m, 1.2f);
  }
}

TEST(UprightBox, FootprintCornersInTheGroundAndMapFrames)
{
  UprightBox box;
  box.centre = {1.0f, 2.0f};
  box.yaw_rad = pi / 2; // length along y
  box.length_m = 4.0f;
  box.width_m = 2.0f;
  box.height_m = 1.5f;
  const auto footprint = box.footprint();
  const Eigen::Vector2f expected[4] = {{2.0f, 0.0f}, {2.0f, 4.0f}, {0.0f, 4.0f}, {0.0f, 0.0f}};
  for (int i = 0; i < 4; ++i)
    EXPECT_LT((footprint[i] - expected[i]).norm(), 1e-6f)
        << i << ": " << footprint[i].transpose();
  // Counter-clockwise: positive shoelace area = length × width.
  double area = 0.0;
  for (int i = 0; i < 4; ++i)
    area += footprint[i].x() * footprint[(i + 1) % 4].y() - footprint[(i + 1) % 4].x() * footprint[i].y();
  EXPECT_NEAR(area / 2.0, 8.0, 1e-5);

  // Map frame: the robot at (10, 20) heading north (turned +90°).
  Eigen::Isometry3d map_T_ground = Eigen::Isometry3d::Identity();
  map_T_ground.translate(Eigen::Vector3d(10.0, 20.0, 0.3));
  map_T_ground.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const auto footprint_map = box.footprintIn(map_T_ground);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d rotated(10.0 - expected[i].y(), 20.0 + expected[i].x());
    EXPECT_LT((footprint_map[i] - rotated).norm(), 1e-6) << i;
  }
  const auto corners = box.corners();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(corners[i].head<2>(), footprint[i]);
    EXPECT_EQ(corners[i].z(), 0.0f);
    EXPECT_EQ(corners[i + 4].head<2>(), footprint[i]);
    EXPECT_EQ(corners[i + 4].z(), 1.5f);
  }
}

TEST(UprightBox, OnePointGivesAZeroFootprintAtThePoint)
{
  const UprightBox box = fitUprightBox({Eigen::Vector3f(1.0f, -2.0f, 0.7f)});
  EXPECT_EQ(box.centre, Eigen::Vector2f(1.0f, -2.0f));
  EXPECT_EQ(box.yaw_rad, 0.0f);
  EXPECT_EQ(box.length_m, 0.0f);
  EXPECT_EQ(box.width_m, 0.0f);
  EXPECT_EQ(box.height_m, 0.7f);
}

TEST(UprightBox, EmptyOrNonFiniteClustersAreRejected)
{
  using pcl_terrain::InvalidInput;
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidInput>([] { fitUprightBox({}); }),
            "[pcl_terrain::fitUprightBox] the cluster has 0 points; expected at least 1");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidInput>(
                [&] { fitUprightBox({Eigen::Vector3f(0.0f, 0.0f, 1.0f), Eigen::Vector3f(nan, 0.0f, 1.0f)}); }),
            "[pcl_terrain::fitUprightBox] point 1 = (nan   0   1) is not finite; expected finite coordinates");
}

// A camera looking along the LiDAR's x axis from 1 m above the ground: corners project by hand.
TEST(UprightBox, ProjectsIntoTheCameraImage)
{
  pcl_terrain::CameraModel camera;
  Eigen::Matrix3d camera_R_lidar;
  camera_R_lidar << 0, -1, 0, 0, 0, -1, 1, 0, 0; // x right = −y, y down = −z, z forward = x
  camera.camera_T_lidar.linear() = camera_R_lidar;
  Eigen::Isometry3f ground_T_lidar = Eigen::Isometry3f::Identity();
  ground_T_lidar.translation() = Eigen::Vector3f(0.0f, 0.0f, 1.0f);

  UprightBox box;
  box.centre = {4.5f, 0.0f};
  box.length_m = 1.0f; // x from 4 to 5
  box.width_m = 2.0f;  // y from −1 to 1
  box.height_m = 2.0f;
  const auto pixels = pcl_terrain::projectUprightBox(box, camera, ground_T_lidar);
  // Corner 0 = (4, −1, 0): camera (1, 1, 4) → (525/4 + 319.5, 525/4 + 239.5).
  ASSERT_TRUE(pixels[0].has_value());
  EXPECT_NEAR(pixels[0]->x(), 450.75, 1e-4);
  EXPECT_NEAR(pixels[0]->y(), 370.75, 1e-4);
  // Corner 6 = (5, 1, 2): camera (−1, −1, 5) → (−105 + 319.5, −105 + 239.5).
  ASSERT_TRUE(pixels[6].has_value());
  EXPECT_NEAR(pixels[6]->x(), 214.5, 1e-4);
  EXPECT_NEAR(pixels[6]->y(), 134.5, 1e-4);

  // Behind the camera: no pixel.
  box.centre = {-4.5f, 0.0f};
  for (const auto& pixel : pcl_terrain::projectUprightBox(box, camera, ground_T_lidar))
    EXPECT_FALSE(pixel.has_value());
}

} // namespace
