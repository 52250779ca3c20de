// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>

#include <pcl/io/pcd_io.h>

#include "file_text.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using pcl_terrain::FrameSource;
using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::IoError;
using pcl_terrain::SourceFrame;
using pcl_terrain_test::errorMessage;

const std::string campus_drive = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";

class FrameSourceTest : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  /** A PCD of `points` points whose x is `first_x`, first_x + 1, … */
  std::string
  writePcd(const fs::path& path, int points, float first_x)
  {
    fs::create_directories(path.parent_path());
    pcl::PointCloud<pcl::PointXYZI> cloud;
    for (int i = 0; i < points; ++i)
      cloud.push_back(pcl::PointXYZI(first_x + static_cast<float>(i), 0.0f, -1.0f, 10.0f));
    pcl::io::savePCDFileBinary(path.string(), cloud);
    return path.string();
  }

  /** A KITTI .bin scan of `points` records (x, 0, -1, 0.5). */
  static void
  writeBin(const fs::path& path, int points)
  {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < points; ++i) {
      const float record[4] = {1.0f + static_cast<float>(i), 0.0f, -1.0f, 0.5f};
      out.write(reinterpret_cast<const char*>(record), sizeof(record));
    }
  }

  /** A sequence of `scans` scans; pose i of camera 0: translation (i, 2i, 3i), rotation by 0.1 i
   * rad about the camera's y axis (down, so a turn to the right seen from above). */
  fs::path
  writeSequence(int scans, int pose_lines, bool calib = true)
  {
    const fs::path sequence = dir_ / "sequence";
    for (int i = 0; i < scans; ++i) {
      char name[16];
      std::snprintf(name, sizeof(name), "%06d.bin", i);
      writeBin(sequence / "velodyne" / name, 3 + i);
    }
    std::ofstream poses(sequence / "poses.txt");
    for (int i = 0; i < pose_lines; ++i) {
      const double a = 0.1 * i;
      poses << std::cos(a) << " 0 " << std::sin(a) << ' ' << i << " 0 1 0 " << 2 * i << ' ' << -std::sin(a) << " 0 "
            << std::cos(a) << ' ' << 3 * i << "\n";
    }
    if (calib)
      // KITTI's axes: camera z forward = LiDAR x, camera x right = −LiDAR y, camera y down = −LiDAR z; offset (0.1, 0.2, 0.3).
      std::ofstream(sequence / "calib.txt") << "P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 0 -1 0 0.1 0 0 -1 0.2 1 0 0 0.3\n";
    std::ofstream times(sequence / "times.txt");
    for (int i = 0; i < scans; ++i)
      times << 0.1 * i << "\n";
    return sequence;
  }
};

TEST_F(FrameSourceTest, CloudFileGivesItsCloudAndNothingElse)
{
  const std::string file = writePcd(dir_ / "scan.pcd", 4, 1.0f);
  const FrameSource source = pcl_terrain::io::openFrameSource({file});
  ASSERT_EQ(source.size(), 1u);
  const SourceFrame frame = source.read(0);
  EXPECT_EQ(frame.name, file);
  EXPECT_EQ(frame.stem, "scan");
  EXPECT_FALSE(frame.continues_previous);
  ASSERT_TRUE(frame.cloud);
  ASSERT_EQ(frame.cloud->size(), 4u);
  EXPECT_FLOAT_EQ((*frame.cloud)[3].x, 4.0f);
  EXPECT_TRUE(frame.labels.empty());
  EXPECT_TRUE(frame.image.empty());
  EXPECT_FALSE(frame.camera);
  EXPECT_FALSE(frame.world_T_lidar);
  EXPECT_FALSE(frame.odometry);
  EXPECT_FALSE(frame.stamp_s);
}

TEST_F(FrameSourceTest, FoldersGiveTheirCloudsByNameWithUniqueStems)
{
  writePcd(dir_ / "a" / "2.pcd", 2, 20.0f);
  writePcd(dir_ / "a" / "1.pcd", 1, 10.0f);
  std::ofstream(dir_ / "a" / "notes.txt") << "not a cloud";
  writePcd(dir_ / "b" / "1.pcd", 3, 30.0f);
  pcl_terrain::io::FrameSourceOptions options;
  options.clouds_in_sequence = true;
  const FrameSource source = pcl_terrain::io::openFrameSource({(dir_ / "a").string(), (dir_ / "b").string()}, options);
  ASSERT_EQ(source.size(), 3u);
  EXPECT_EQ(source.names(), (std::vector<std::string>{(dir_ / "a" / "1.pcd").string(), (dir_ / "a" / "2.pcd").string(),
                                                       (dir_ / "b" / "1.pcd").string()}));
  EXPECT_EQ(source.read(0).stem, "1");
  EXPECT_EQ(source.read(1).stem, "2");
  EXPECT_EQ(source.read(2).stem, "1_2");
  EXPECT_FALSE(source.read(0).continues_previous);
  EXPECT_TRUE(source.read(1).continues_previous);
  EXPECT_TRUE(source.read(2).continues_previous);
  EXPECT_FLOAT_EQ((*source.read(2).cloud)[0].x, 30.0f);
  EXPECT_EQ(source.read(2).index, 2u);
}

TEST_F(FrameSourceTest, KittiSequenceGivesLidarPosesThroughTheCalibration)
{
  const fs::path sequence = writeSequence(3, 5);
  const FrameSource source = pcl_terrain::io::openFrameSource({sequence.string()});
  ASSERT_EQ(source.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const SourceFrame frame = source.read(i);
    EXPECT_EQ(frame.cloud->size(), 3 + i);
    EXPECT_EQ(frame.continues_previous, i > 0);
    ASSERT_TRUE(frame.stamp_s);
    EXPECT_DOUBLE_EQ(*frame.stamp_s, 0.1 * static_cast<double>(i));
    ASSERT_TRUE(frame.world_T_lidar);
    // A turn about the camera's y (down) is a turn about the LiDAR's z (up) the other way.
    EXPECT_TRUE(frame.world_T_lidar->linear().isApprox(
        Eigen::AngleAxisd(-0.1 * static_cast<double>(i), Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-6))
        << i;
  }
  // Frame 1 by hand, inv(Tr) · P · Tr with Tr = (R, t): translation R^T (P_R t + p − t), and R^T
  // takes camera (x, y, z) to LiDAR (z, −x, −y): p = (1, 2, 3) → (3, −1, −2); t = (0.1, 0.2, 0.3)
  // turned by 0.1 rad about y, minus t, is (0.1 (cos − 1) + 0.3 sin, 0, −0.1 sin + 0.3 (cos − 1)).
  const double c = std::cos(0.1), s = std::sin(0.1);
  const Eigen::Vector3d expected(3.0 + (-0.1 * s + 0.3 * (c - 1.0)), -1.0 - (0.1 * (c - 1.0) + 0.3 * s), -2.0);
  EXPECT_TRUE(source.read(1).world_T_lidar->translation().isApprox(expected, 1e-6))
      << source.read(1).world_T_lidar->translation().transpose();
}

TEST_F(FrameSourceTest, KittiLabelsGiveTheirInstanceIdsAsAChannel)
{
  const fs::path sequence = writeSequence(2, 2);
  // Scan 0 (3 points): a car of instance 7, a car of instance 9, a trunk (class 71) of none.
  fs::create_directories(sequence / "labels");
  const std::uint32_t labels[3] = {(7u << 16) | 10u, (9u << 16) | 10u, 71u};
  std::ofstream(sequence / "labels" / "000000.label", std::ios::binary)
      .write(reinterpret_cast<const char*>(labels), sizeof(labels));
  pcl_terrain::io::FrameSourceOptions options;
  options.read.label_map = "semantickitti_objects";
  const FrameSource source = pcl_terrain::io::openFrameSource({sequence.string()}, options);
  const SourceFrame labelled = source.read(0);
  EXPECT_EQ(labelled.instances, (std::vector<int>{7, 9, 0}));
  ASSERT_EQ(labelled.labels.size(), 3u);
  EXPECT_EQ(labelled.class_names.at(static_cast<std::size_t>(labelled.labels[0])), "car");
  EXPECT_EQ(labelled.class_names.at(static_cast<std::size_t>(labelled.labels[2])), "trunk");
  EXPECT_TRUE(labelled.objects.empty()); // the labels are the object classes here
  EXPECT_TRUE(source.read(1).instances.empty()); // no .label file
}

TEST_F(FrameSourceTest, KittiSequenceWithoutCalibrationTakesPosesAsLidarPoses)
{
  const fs::path sequence = writeSequence(2, 2, false);
  const FrameSource source = pcl_terrain::io::openFrameSource({sequence.string()});
  EXPECT_TRUE(source.read(1).world_T_lidar->translation().isApprox(Eigen::Vector3d(1.0, 2.0, 3.0), 1e-6));
}

TEST_F(FrameSourceTest, DriveGivesImagesCameraPosesOdometryAndStamps)
{
  const pcl_terrain::io::DriveInfo info = pcl_terrain::io::readDriveInfo(campus_drive);
  const FrameSource source = pcl_terrain::io::openFrameSource({campus_drive});
  ASSERT_EQ(source.size(), info.frames.size());
  EXPECT_EQ(source.name(12), campus_drive + "#12");
  const SourceFrame with_image = source.read(12);
  EXPECT_EQ(with_image.stem, "campus_default_000012");
  EXPECT_TRUE(with_image.continues_previous);
  EXPECT_FALSE(source.read(0).continues_previous);
  ASSERT_TRUE(with_image.camera);
  EXPECT_EQ(with_image.camera->fx, 500.0);
  EXPECT_EQ(with_image.image.cols, 640);
  EXPECT_EQ(with_image.image.type(), CV_8UC3);
  EXPECT_EQ(with_image.label_image.type(), CV_8UC1);
  EXPECT_EQ(with_image.cloud->width * with_image.cloud->height, 59u * 29u);
  EXPECT_EQ(with_image.labels.size(), with_image.cloud->size());
  EXPECT_EQ(with_image.class_names, info.class_names);
  // The true objects: one instance and one object class (or none) per point.
  EXPECT_EQ(with_image.instances.size(), with_image.cloud->size());
  EXPECT_EQ(with_image.objects.size(), with_image.cloud->size());
  EXPECT_EQ(with_image.object_class_names, info.object_classes);
  const auto& record = info.frames[12];
  ASSERT_TRUE(with_image.world_T_lidar && with_image.odometry && with_image.stamp_s);
  EXPECT_TRUE(with_image.world_T_lidar->isApprox(record.world_T_robot * info.calibration.robot_T_lidar, 1e-9));
  EXPECT_EQ(*with_image.odometry, record.odometry);
  EXPECT_DOUBLE_EQ(*with_image.stamp_s, 1.5);
  // Frame 13 has no image; and images are not read when not wanted.
  EXPECT_TRUE(source.read(13).image.empty());
  pcl_terrain::io::FrameSourceOptions lidar_only;
  lidar_only.load_images = false;
  EXPECT_TRUE(pcl_terrain::io::openFrameSource({campus_drive}, lidar_only).read(12).image.empty());
}

TEST_F(FrameSourceTest, MixedInputsKeepTheirOrder)
{
  const std::string file = writePcd(dir_ / "scan.pcd", 2, 0.0f);
  const FrameSource source = pcl_terrain::io::openFrameSource({file, campus_drive});
  EXPECT_EQ(source.name(0), file);
  EXPECT_EQ(source.name(1), campus_drive + "#0");
  EXPECT_FALSE(source.read(1).continues_previous);
}

TEST_F(FrameSourceTest, BadInputsNameTheFileAndWhatWasExpected)
{
  using pcl_terrain::io::openFrameSource;
  EXPECT_NE(errorMessage<IoError>([&] { openFrameSource({(dir_ / "missing.pcd").string()}); }).find("missing.pcd: no such file or directory"),
            std::string::npos);
  fs::create_directories(dir_ / "empty");
  EXPECT_NE(errorMessage<InvalidInput>([&] { openFrameSource({(dir_ / "empty").string()}); })
                .find("empty: folder holds no input file (.pcd, .bin)"),
            std::string::npos);
  const FrameSource none;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { none.read(0); }).find("index = 0; expected < 0"), std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { none.name(3); }).find("index = 3; expected < 0"), std::string::npos);
}

TEST_F(FrameSourceTest, SequenceWithFewerPosesThanScansIsRejected)
{
  const fs::path sequence = writeSequence(3, 2);
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({sequence.string()}); })
                .find("poses.txt: 2 poses for 3 scans; expected one line per scan"),
            std::string::npos);
}

TEST_F(FrameSourceTest, MalformedPosesAndCalibrationNameFileAndLine)
{
  const fs::path sequence = writeSequence(1, 1);
  std::ofstream(sequence / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::readKittiPoses((sequence / "poses.txt").string()); })
                .find("poses.txt:2: 11 numbers; expected 12"),
            std::string::npos);
  std::ofstream(sequence / "poses.txt") << "1 0 0 0 0 1 0 x 0 0 1 0\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({sequence.string()}); })
                .find("poses.txt:1: 'x'; expected a finite number"),
            std::string::npos);
  std::ofstream(sequence / "poses.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::ofstream(sequence / "calib.txt") << "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({sequence.string()}); })
                .find("calib.txt: no 'Tr:' line"),
            std::string::npos);
  std::ofstream(sequence / "calib.txt") << "Tr: 1 0 0\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({sequence.string()}); })
                .find("calib.txt:1: Tr has 3 numbers; expected 12"),
            std::string::npos);
  std::ofstream(sequence / "calib.txt") << "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n";
  std::ofstream(sequence / "times.txt") << "0 1\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({sequence.string()}); })
                .find("times.txt:1: 2 numbers; expected one stamp in seconds"),
            std::string::npos);
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::readKittiPoses((dir_ / "none.txt").string()); })
                .find("none.txt: cannot open the poses"),
            std::string::npos);
}

TEST_F(FrameSourceTest, PosesFifoAndCalibrationFolderAreIoErrorsNotAHang)
{
  const fs::path fifo = dir_ / "poses.txt";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::readKittiPoses(fifo.string()); })
                .find(fifo.string() + ": cannot read the poses: is a FIFO; expected a regular file"),
            std::string::npos);
  const fs::path folder = dir_ / "calib.txt";
  fs::create_directories(folder);
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::readKittiLidarToCamera(folder.string()); })
                .find(folder.string() + ": cannot read the calibration: is a directory; expected a regular file"),
            std::string::npos);
}

TEST_F(FrameSourceTest, DriveWithoutAHeaderFieldIsRejectedWhenOpened)
{
  const fs::path drive = dir_ / "drive";
  fs::copy(campus_drive, drive, fs::copy_options::recursive);
  std::string yaml = pcl_terrain_test::fileText(drive / "drive.yaml");
  const auto at = yaml.find("classes:");
  yaml.erase(at, yaml.find('\n', at) - at + 1);
  std::ofstream(drive / "drive.yaml") << yaml;
  const std::string message =
      errorMessage<InvalidInput>([&] { pcl_terrain::io::openFrameSource({drive.string()}); });
  EXPECT_NE(message.find("drive.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("classes"), std::string::npos) << message;
}

TEST_F(FrameSourceTest, DriveFrameWhoseFileIsMissingFailsAloneWhenRead)
{
  const fs::path drive = dir_ / "drive";
  fs::copy(campus_drive, drive, fs::copy_options::recursive);
  fs::remove(drive / "frames" / "000002.pcd");
  const FrameSource source = pcl_terrain::io::openFrameSource({drive.string()});
  EXPECT_NO_THROW(source.read(1));
  EXPECT_NE(errorMessage<IoError>([&] { source.read(2); }).find("000002.pcd"), std::string::npos);
  EXPECT_NO_THROW(source.read(3));
}

} // namespace
