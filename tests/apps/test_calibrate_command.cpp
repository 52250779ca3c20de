// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Integration tests of `pcl_terrain calibrate`: simulated drives in, the simulator's camera and
// extrinsic out, and bad input.
#include "../calibration/calibration_scenes.h"

#include <run_tool.h>

#include <pcl_terrain/calibration/lidar_boards.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/drive.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pcl_terrain::test::runTool;

// One scratch tree per process: ctest runs the tests of this file as parallel processes, and each
// writes its own tilted drives.
const fs::path scratch_root =
    fs::temp_directory_path() / ("pcl_terrain_test_calibrate_" + std::to_string(::getpid()));

/** Removes the process's scratch tree when the tests end. */
class ScratchCleanup : public ::testing::Environment {
public:
  void
  TearDown() override
  {
    fs::remove_all(scratch_root);
  }
};

const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string
readText(const fs::path& path)
{
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

json
readJson(const fs::path& path)
{
  return json::parse(readText(path));
}

/** Drive `i` of the calibration world's six, one per head tilt, written on first use: each test
 * process (ctest runs every test alone) simulates only the drives its test reads. */
const std::string&
tiltedDrive(std::size_t i)
{
  static const auto tilts = pcl_terrain::test::calibrationTilts();
  static std::vector<std::string> written(tilts.size());
  if (written.at(i).empty()) {
    const fs::path directory = scratch_root / ("tilted_" + std::to_string(i));
    fs::remove_all(directory);
    pcl_terrain::test::writeTiltedDrive(directory.string(), tilts[i], 0, 16);
    written[i] = directory.string();
  }
  return written[i];
}

/** All six drives of the calibration world. */
std::vector<std::string>
tiltedDrives()
{
  std::vector<std::string> drives;
  for (std::size_t i = 0; i < pcl_terrain::test::calibrationTilts().size(); ++i)
    drives.push_back(tiltedDrive(i));
  return drives;
}

std::string
joined(const std::vector<std::string>& paths)
{
  std::string text;
  for (const auto& path : paths)
    text += " " + path;
  return text;
}

class CalibrateCommand : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    scratch_ = scratch_root / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(scratch_);
    fs::create_directories(scratch_);
  }

  fs::path scratch_;
};

TEST_F(CalibrateCommand, IntrinsicsThenExtrinsicRecoverTheSimulatorsCalibrationAndTheYamlServesAsADriveCamera)
{
  // Step 1: the intrinsics from a drive past the boards of the intrinsics world.
  const fs::path level = scratch_ / "level";
  pcl_terrain::test::writeTiltedDrive(level.string(), {}, 0, 4);
  const fs::path intrinsics = scratch_ / "intrinsics";
  const auto first = runTool("calibrate " + level.string() + " --intrinsics-only -o " + intrinsics.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const json intrinsics_report = readJson(intrinsics / "report.json");
  EXPECT_LT(std::abs(intrinsics_report["intrinsics"]["error"]["fx_percent"].get<double>()), 1.0);
  EXPECT_LT(std::abs(intrinsics_report["intrinsics"]["error"]["fy_percent"].get<double>()), 1.0);
  EXPECT_LT(std::abs(intrinsics_report["intrinsics"]["error"]["cx_px"].get<double>()), 5.0);
  EXPECT_LT(intrinsics_report["intrinsics"]["rms_reprojection_px"].get<double>(), 0.5);
  EXPECT_EQ(intrinsics_report["intrinsics"]["images"].size(), 36u);
  EXPECT_FALSE(intrinsics_report.contains("extrinsic"));
  EXPECT_EQ(readText(intrinsics / "calibration.yaml").find("camera_T_lidar:"), std::string::npos);

  // Step 2: the extrinsic from the tilted drives with those intrinsics.
  const fs::path out = scratch_ / "out";
  const auto result = runTool("calibrate" + joined(tiltedDrives()) + " --intrinsics " +
                              (intrinsics / "calibration.yaml").string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("[54/54]"), std::string::npos) << result.output;
  const json report = readJson(out / "report.json");
  // A focal length off by e scales every board's camera distance by e (0.5 % of 2 m = 1 cm), so
  // this holds while the intrinsics are within about 0.3 % (here 0.16 %: 0.42 cm, 0.22 deg;
  // docs/classification.md, "Calibration").
  EXPECT_LT(report["extrinsic"]["error"]["translation_m"].get<double>(), 0.01);
  EXPECT_LT(report["extrinsic"]["error"]["rotation_deg"].get<double>(), 0.5);
  EXPECT_EQ(report["extrinsic"]["pairs"].size(), 54u);
  EXPECT_GE(report["extrinsic"]["boards"].get<int>(), 80);
  EXPECT_LT(report["extrinsic"]["rms_point_to_plane_m"].get<double>(), 0.02);
  // The simulated camera looks the LiDAR's way, 0.2 m above it in the robot frame.
  const json& camera = report["extrinsic"]["camera_in_lidar"];
  EXPECT_NEAR(camera["roll_deg"].get<double>(), 0.0, 0.5);
  EXPECT_NEAR(camera["pitch_deg"].get<double>(), 0.0, 0.5);
  EXPECT_NEAR(camera["yaw_deg"].get<double>(), 0.0, 0.5);
  EXPECT_NEAR(camera["translation_m"][2].get<double>(), 0.2 * std::cos(25.0 * M_PI / 180.0), 0.01);

  // calibration.yaml replaces the camera: block (the last key) of a drive.yaml.
  const fs::path copy = scratch_ / "drive_copy";
  fs::copy(tiltedDrive(0), copy, fs::copy_options::recursive);
  const std::string drive_yaml = readText(copy / "drive.yaml");
  std::ofstream(copy / "drive.yaml") << drive_yaml.substr(0, drive_yaml.find("\ncamera:") + 1)
                                     << readText(out / "calibration.yaml");
  const pcl_terrain::io::DriveInfo info = pcl_terrain::io::readDriveInfo(copy.string());
  EXPECT_NEAR(info.calibration.camera.fx, report["intrinsics"]["fx"].get<double>(), 1e-6);
  const auto& t = report["extrinsic"]["camera_T_lidar"]["translation"];
  EXPECT_NEAR(info.calibration.camera.camera_T_lidar.translation().y(), t[1].get<double>(), 1e-6);
}

TEST_F(CalibrateCommand, NoBoardInTheImagesIsAnErrorNamingThem)
{
  const fs::path drive = scratch_ / "drive";
  pcl_terrain::test::writeTiltedDrive(drive.string(), {}, 2, 1,
                                      std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/two_patches.yaml");
  const auto result = runTool("calibrate " + drive.string() + " -o " + (scratch_ / "out").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("0 checkerboard views (7 x 7 inner corners) in 2 images; expected at least 3; no board "
                               "found in " +
                               (drive / "frames" / "000000.png").string() + ", " +
                               (drive / "frames" / "000001.png").string()),
            std::string::npos)
      << result.output;
}

TEST_F(CalibrateCommand, AnImageOfAnotherSizeThanTheCalibrationIsReportedAndSkipped)
{
  const fs::path drive = scratch_ / "drive";
  fs::copy(tiltedDrive(1), drive, fs::copy_options::recursive);
  const fs::path image = drive / "frames" / "000000.png";
  cv::Mat small;
  cv::resize(cv::imread(image.string()), small, cv::Size(320, 240));
  cv::imwrite(image.string(), small);
  const fs::path out = scratch_ / "out";
  const auto result = runTool("calibrate " + drive.string() + " " + joined({tiltedDrive(2), tiltedDrive(3)}) +
                              " -o " + out.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find(image.string() + ": 320 x 240 pixels; expected 640 x 480"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("1 of 27 inputs failed"), std::string::npos) << result.output;
  const json report = readJson(out / "report.json"); // the others were calibrated
  EXPECT_EQ(report["failed"].size(), 1u);
  EXPECT_EQ(report["extrinsic"]["pairs"].size(), 26u);
}

TEST_F(CalibrateCommand, TooFewPairsAndUnreadableFilesAreErrors)
{
  const fs::path frames = fs::path(tiltedDrive(0)) / "frames";
  // One pair with a box around one board: one observation.
  const auto scan = pcl_terrain::io::readCloud((frames / "000000.pcd").string());
  const auto boards = pcl_terrain::findLidarBoards(*scan.cloud);
  ASSERT_FALSE(boards.empty());
  Eigen::AlignedBox3d box;
  for (const auto& p : boards.front().points)
    box.extend(p);
  std::ostringstream box_option;
  box_option << " --box " << box.min().x() - 0.03 << "," << box.max().x() + 0.03 << "," << box.min().y() - 0.03 << ","
             << box.max().y() + 0.03 << "," << box.min().z() - 0.03 << "," << box.max().z() + 0.03;
  const auto one_pair = runTool("calibrate --pair " + (frames / "000000.png").string() + " " +
                                (frames / "000000.pcd").string() + box_option.str() + " -o " + (scratch_ / "one").string());
  EXPECT_EQ(one_pair.exit_code, 1) << one_pair.output;
  EXPECT_NE(one_pair.output.find("1 board observations; expected at least 3"), std::string::npos) << one_pair.output;

  const fs::path fake = scratch_ / "not_an_image.png";
  std::ofstream(fake) << "not a PNG";
  const auto unreadable = runTool("calibrate " + fake.string() + " -o " + (scratch_ / "bad").string());
  EXPECT_EQ(unreadable.exit_code, 1);
  EXPECT_NE(unreadable.output.find(fake.string() + ": cannot decode the image"), std::string::npos) << unreadable.output;
  EXPECT_NE(unreadable.output.find("none of the 1 images could be read"), std::string::npos) << unreadable.output;

  const fs::path bad_cloud = scratch_ / "bad.pcd";
  std::ofstream(bad_cloud) << "# .PCD v0.7\nFIELDS x\n";
  const auto corrupt = runTool("calibrate --pair " + (frames / "000000.png").string() + " " + bad_cloud.string() +
                               " -o " + (scratch_ / "corrupt").string());
  EXPECT_EQ(corrupt.exit_code, 1);
  EXPECT_NE(corrupt.output.find(bad_cloud.string()), std::string::npos) << corrupt.output;
}

TEST_F(CalibrateCommand, UsageErrorsExitWith2AndHelpShowsExamples)
{
  // The pattern and the box are checked before any input is read: an existing folder will do.
  EXPECT_EQ(runTool("calibrate -o " + scratch_.string()).exit_code, 2);
  const auto pattern = runTool("calibrate " + scratch_.string() + " --pattern 7by5");
  EXPECT_EQ(pattern.exit_code, 2);
  EXPECT_NE(pattern.output.find("expected COLUMNSxROWS"), std::string::npos) << pattern.output;
  EXPECT_EQ(runTool("calibrate " + scratch_.string() + " --box 1,0,0,1,0,1").exit_code, 2);
  EXPECT_EQ(runTool("calibrate --pair " + (scratch_ / "missing.png").string() + " x.pcd").exit_code, 2);
  const auto help = runTool("calibrate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--intrinsics-only"), std::string::npos);
  EXPECT_NE(help.output.find("Examples:"), std::string::npos);
}

} // namespace
