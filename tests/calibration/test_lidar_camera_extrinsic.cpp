// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/calibration/lidar_camera_extrinsic.h>
#include <pcl_terrain/common/error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using pcl_terrain::BoardObservation;

/** A 0.8 m board seen by both sensors: plane in the camera frame, noisy LiDAR points on it. */
BoardObservation
board(const Eigen::Isometry3d& camera_T_lidar, const Eigen::Vector3d& centre_c, const Eigen::Vector3d& tilt,
      std::mt19937& rng, double noise_m)
{
  const Eigen::Vector3d normal = (Eigen::Vector3d(0, 0, -1) + tilt).normalized(); // facing the camera
  const Eigen::Vector3d u = normal.cross(Eigen::Vector3d::UnitY()).normalized(), v = normal.cross(u);
  std::uniform_real_distribution<double> side(-0.4, 0.4);
  std::normal_distribution<double> along(0.0, noise_m);
  BoardObservation observation;
  observation.camera_plane.normal = normal;
  observation.camera_plane.distance = normal.dot(centre_c);
  if (observation.camera_plane.distance < 0.0) {
    observation.camera_plane.normal = -normal;
    observation.camera_plane.distance = -observation.camera_plane.distance;
  }
  const Eigen::Isometry3d lidar_T_camera = camera_T_lidar.inverse();
  for (int i = 0; i < 150; ++i) {
    // One draw a statement: the operands of + are evaluated in an unspecified order (gcc from the
    // right, clang from the left), and the figures asserted below are those of gcc's draws.
    const double off_plane = along(rng), along_v = side(rng), along_u = side(rng);
    const Eigen::Vector3d p_c = centre_c + along_u * u + along_v * v + off_plane * normal;
    observation.lidar_points.push_back(lidar_T_camera * p_c);
  }
  return observation;
}

Eigen::Isometry3d
trueExtrinsic()
{
  Eigen::Matrix3d level; // camera x = −y, y = −z, z = x of the LiDAR
  level << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).toRotationMatrix() * level;
  t.translation() = Eigen::Vector3d(0.08, -0.12, 0.05);
  return t;
}

std::vector<BoardObservation>
boards(double noise_m)
{
  std::mt19937 rng{42};
  const Eigen::Isometry3d truth = trueExtrinsic();
  std::vector<BoardObservation> observations;
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> poses{
      {{0.0, 0.0, 2.0}, {0.3, 0.0, 0.0}},  {{-0.5, 0.2, 2.5}, {-0.3, 0.2, 0.0}}, {{0.6, -0.1, 3.0}, {0.0, -0.35, 0.0}},
      {{0.2, 0.3, 2.2}, {0.2, 0.3, 0.0}},  {{-0.3, -0.3, 3.5}, {-0.2, -0.3, 0.0}}, {{0.4, 0.1, 2.8}, {0.4, 0.4, 0.0}}};
  for (const auto& [centre, tilt] : poses)
    observations.push_back(board(truth, centre, tilt, rng, noise_m));
  return observations;
}

double
angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
  return Eigen::AngleAxisd(a * b.transpose()).angle() * 180.0 / M_PI;
}

TEST(CalibrateLidarCamera, RecoversAKnownExtrinsicWithin1cmAndHalfADegree)
{
  const auto result = pcl_terrain::calibrateLidarCamera(boards(0.01)); // 1 cm range noise
  const Eigen::Isometry3d truth = trueExtrinsic();
  EXPECT_LT((result.camera_T_lidar.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(angleDeg(result.camera_T_lidar.linear(), truth.linear()), 0.5);
  EXPECT_NEAR(result.rms_point_to_plane_m, 0.01, 0.002); // the noise that was added
}

TEST(CalibrateLidarCamera, NoiseFreeBoardsAreExactAndTheFirstStageIsClose)
{
  const auto result = pcl_terrain::calibrateLidarCamera(boards(0.0));
  const Eigen::Isometry3d truth = trueExtrinsic();
  EXPECT_LT((result.camera_T_lidar.translation() - truth.translation()).norm(), 1e-6);
  EXPECT_LT(angleDeg(result.camera_T_lidar.linear(), truth.linear()), 1e-5);
  EXPECT_LT((result.first_stage.translation() - truth.translation()).norm(), 1e-6);
  EXPECT_LT(result.rms_point_to_plane_m, 1e-9);
}

TEST(CalibrateLidarCamera, TooFewOrParallelBoardsAreRejected)
{
  auto observations = boards(0.0);
  observations.resize(2);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::calibrateLidarCamera(observations); })
                .find("2 board observations; expected at least 3"),
            std::string::npos);
  std::mt19937 rng{1};
  std::vector<BoardObservation> parallel;
  for (int i = 0; i < 4; ++i)
    parallel.push_back(board(trueExtrinsic(), {0.1 * i, 0.0, 2.0 + 0.5 * i}, {0.0, 0.0, 0.0}, rng, 0.0));
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::calibrateLidarCamera(parallel); })
                .find("do not span 3-D"),
            std::string::npos);
}

TEST(FitPlane, RecoversAnAnalyticPlane)
{
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      points.emplace_back(i, j, 2.0 + 0.5 * i); // z = 2 + x/2
  const auto plane = pcl_terrain::fitPlane(points);
  const Eigen::Vector3d expected = Eigen::Vector3d(-0.5, 0.0, 1.0).normalized();
  EXPECT_NEAR(std::abs(plane.normal.dot(expected)), 1.0, 1e-12);
  EXPECT_NEAR(plane.distance, 2.0 * expected.z(), 1e-12);
  EXPECT_THROW(pcl_terrain::fitPlane({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), pcl_terrain::InvalidInput);
}

/** camera_T_lidar of a camera at `position` whose body axes are turned by lidar_R_body. */
Eigen::Isometry3d
mountedCamera(const Eigen::Matrix3d& lidar_R_body, const Eigen::Vector3d& position)
{
  Eigen::Matrix3d optical_R_body; // body x forward = optical z, body y left = −optical x, body z up = −optical y
  optical_R_body << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  Eigen::Isometry3d lidar_T_camera = Eigen::Isometry3d::Identity();
  lidar_T_camera.linear() = lidar_R_body * optical_R_body.transpose();
  lidar_T_camera.translation() = position;
  return lidar_T_camera.inverse();
}

TEST(CameraMounting, ForwardLookingCameraHasZeroAnglesAndItsPosition)
{
  const auto mounting = pcl_terrain::cameraMounting(mountedCamera(Eigen::Matrix3d::Identity(), {0.1, 0.2, 0.3}));
  EXPECT_TRUE(mounting.translation_m.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-12));
  EXPECT_NEAR(mounting.roll_deg, 0.0, 1e-9);
  EXPECT_NEAR(mounting.pitch_deg, 0.0, 1e-9);
  EXPECT_NEAR(mounting.yaw_deg, 0.0, 1e-9);
}

TEST(CameraMounting, TiltsAndTurnsComeBackAsTheirAngles)
{
  constexpr double deg = M_PI / 180.0;
  // Z-Y-X: yaw 30° left, then pitch 10° down, then roll 5°.
  const Eigen::Matrix3d lidar_R_body = (Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(10 * deg, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(5 * deg, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
  const auto mounting = pcl_terrain::cameraMounting(mountedCamera(lidar_R_body, Eigen::Vector3d::Zero()));
  EXPECT_NEAR(mounting.yaw_deg, 30.0, 1e-9);
  EXPECT_NEAR(mounting.pitch_deg, 10.0, 1e-9);
  EXPECT_NEAR(mounting.roll_deg, 5.0, 1e-9);
  // A positive pitch looks down: the optical axis has a negative z in the LiDAR frame.
  EXPECT_LT((lidar_R_body * Eigen::Vector3d::UnitX()).z(), 0.0);
}

TEST(RotationError, IsTheAngleBetweenTheOrientations)
{
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity(), b = Eigen::Isometry3d::Identity();
  a.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 2).normalized()).toRotationMatrix();
  b.translation() = Eigen::Vector3d(5, 0, 0); // translation does not count
  EXPECT_NEAR(pcl_terrain::rotationErrorDeg(a, b), 0.3 * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(pcl_terrain::rotationErrorDeg(a, a), 0.0, 1e-9);
}

} // namespace
