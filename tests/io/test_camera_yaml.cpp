// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/camera_yaml.h>
#include <pcl_terrain/io/drive.h>

#include "../common/error_message.h"
#include "../common/scratch_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace pcl_terrain;
using pcl_terrain_test::errorMessage;
using ::testing::HasSubstr;

namespace {

CameraModel
tiltedCamera()
{
  CameraModel camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = 512.25;
  camera.fy = 498.5;
  camera.cx = 321.125;
  camera.cy = 237.75;
  camera.distortion = {-0.12, 0.031, 0.0005, -0.0002, 0.0};
  camera.camera_T_lidar = Eigen::Isometry3d::Identity();
  camera.camera_T_lidar.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  camera.camera_T_lidar.translation() = Eigen::Vector3d(0.05, 0.18, -0.09);
  return camera;
}

using CameraYaml = pcl_terrain_test::ScratchDirectoryTest;

} // namespace

TEST_F(CameraYaml, RoundTripKeepsIntrinsicsDistortionAndExtrinsic)
{
  const CameraModel camera = tiltedCamera();
  const CameraModel read = io::readCameraYaml(write("camera.yaml", io::cameraYaml(camera, true, "two\nlines")));
  EXPECT_EQ(read.width, 640);
  EXPECT_EQ(read.height, 480);
  EXPECT_DOUBLE_EQ(read.fx, 512.25);
  EXPECT_DOUBLE_EQ(read.fy, 498.5);
  EXPECT_DOUBLE_EQ(read.cx, 321.125);
  EXPECT_DOUBLE_EQ(read.cy, 237.75);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(read.distortion[i], camera.distortion[i], 1e-12);
  EXPECT_TRUE(read.camera_T_lidar.isApprox(camera.camera_T_lidar, 1e-8));
}

TEST_F(CameraYaml, CommentLinesComeFirstAndIntrinsicsAloneReadAsIdentityExtrinsic)
{
  const std::string text = io::cameraYaml(tiltedCamera(), false, "calibrated\nby a test");
  EXPECT_EQ(text.rfind("# calibrated\n# by a test\ncamera:", 0), 0u) << text;
  EXPECT_EQ(text.find("camera_T_lidar"), std::string::npos);
  const CameraModel read = io::readCameraYaml(write("intrinsics.yaml", text));
  EXPECT_TRUE(read.camera_T_lidar.isApprox(Eigen::Isometry3d::Identity()));
}

TEST_F(CameraYaml, ADriveYamlIsACalibrationFile)
{
  // drive.yaml's camera block is written by the same code: readCameraYaml() takes a drive.yaml.
  io::DriveInfo info;
  info.class_names = {"asphalt", "grass"};
  info.setting = "midday";
  info.calibration.has_camera = true;
  info.calibration.camera = tiltedCamera();
  io::DriveWriter((dir_ / "drive").string(), info, "{}\n").finish();
  const CameraModel read = io::readCameraYaml((dir_ / "drive" / "drive.yaml").string());
  EXPECT_DOUBLE_EQ(read.fx, 512.25);
  EXPECT_TRUE(read.camera_T_lidar.isApprox(tiltedCamera().camera_T_lidar, 1e-8));
}

TEST_F(CameraYaml, MissingKeyIsNamedWithFileAndLine)
{
  const std::string path = write("bad.yaml", "camera:\n  width: 640\n  height: 480\n  fx: 500\n  fy: 500\n  cx: 320\n"
                                             "  distortion: [0, 0, 0, 0, 0]\n");
  EXPECT_THAT(errorMessage<InvalidInput>([&] { io::readCameraYaml(path); }), HasSubstr(path + ":2: missing key 'cy'"));
}

TEST_F(CameraYaml, DistortionOfFourValuesIsRefused)
{
  const std::string path = write("bad.yaml", "camera: {width: 640, height: 480, fx: 500, fy: 500, cx: 320, cy: 240, "
                                             "distortion: [0, 0, 0, 0]}\n");
  EXPECT_THAT(errorMessage<InvalidInput>([&] { io::readCameraYaml(path); }), HasSubstr("distortion has 4 values; expected 5"));
}

TEST_F(CameraYaml, NonUnitQuaternionIsRefused)
{
  const std::string path = write("bad.yaml", "camera: {width: 640, height: 480, fx: 500, fy: 500, cx: 320, cy: 240, "
                                             "distortion: [0, 0, 0, 0, 0], camera_T_lidar: {translation: [0, 0, 0], "
                                             "rotation_wxyz: [0, 0, 0, 0]}}\n");
  EXPECT_THAT(errorMessage<InvalidInput>([&] { io::readCameraYaml(path); }), HasSubstr("rotation is not a unit quaternion"));
}

TEST_F(CameraYaml, FileWithoutCameraBlockSaysWhatWasExpected)
{
  const std::string path = write("other.yaml", "grid:\n  cell_size: 0.2\n");
  EXPECT_THAT(errorMessage<InvalidInput>([&] { io::readCameraYaml(path); }), HasSubstr("no camera: mapping"));
}

TEST_F(CameraYaml, FolderIsNotACalibrationFile)
{
  EXPECT_THROW(io::readCameraYaml(dir_.string()), IoError);
}

TEST_F(CameraYaml, InvalidIntrinsicsAreRefused)
{
  const std::string path = write("bad.yaml", "camera: {width: 640, height: 480, fx: -5, fy: 500, cx: 320, cy: 240, "
                                             "distortion: [0, 0, 0, 0, 0]}\n");
  EXPECT_THAT(errorMessage<InvalidInput>([&] { io::readCameraYaml(path); }), HasSubstr("camera.fx"));
}
