// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The drive format (io/drive.h): what DriveWriter writes of a simulated drive reads back the same,
// and damaged drives are refused naming the file, the line and the value.
#include <error_message.h>
#include <file_text.h>
#include <sample_worlds.h>
#include <scratch_directory.h>
#include <two_pattern_lidar.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/simulated_drive.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::fileText;
using pcl_terrain_test::twoPatternLidar;

using pcl_terrain_test::worlds_dir;

/** A short drive simulated in memory and written with DriveWriter into `scratch`. */
struct WrittenDrive {
  fs::path dir;
  World world;
  std::vector<SimulatedFrame> frames;
  DriveSimulationParameters parameters;
};

WrittenDrive
writeShortDrive(const pcl_terrain_test::ScratchDirectory& scratch)
{
  WrittenDrive out;
  out.dir = scratch.path() / "drive";
  out.world = io::readWorld(worlds_dir + "two_patches.yaml");
  out.parameters.frames = 4;
  out.parameters.seed = 11;
  out.parameters.lidar = twoPatternLidar();
  out.parameters.camera.width = 160;
  out.parameters.camera.height = 120;
  out.parameters.camera.fx = out.parameters.camera.fy = 125.0;
  out.parameters.camera.cx = 79.5;
  out.parameters.camera.cy = 59.5;
  DriveSimulator simulator(out.world, worldTrajectory(out.world), out.parameters);
  const io::DriveInfo info = io::simulatedDriveInfo(out.world, simulator, "pcl_terrain drive test");
  io::DriveWriter writer(out.dir.string(), info, "# world\n");
  io::TerrainRaster raster;
  raster.classes = rasterizeTerrain(out.world, 0.1);
  raster.resolution_m = 0.1;
  raster.origin_m = out.world.map_min.cast<double>();
  raster.class_names = info.class_names;
  writer.writeTerrainMap(raster);
  io::ElevationRaster elevation;
  elevation.heights = rasterizeElevation(out.world, 0.1);
  elevation.resolution_m = 0.1;
  elevation.origin_m = raster.origin_m;
  elevation.heights.at<float>(0, 0) = NAN; // an unknown cell survives the round trip
  writer.writeElevationMap(elevation);
  while (!simulator.done()) {
    SimulatedFrame frame = simulator.next();
    writer.writeFrame(io::toDriveFrame(frame));
    out.frames.push_back(std::move(frame));
  }
  writer.finish();
  return out;
}

bool
sameImage(const cv::Mat& a, const cv::Mat& b)
{
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

TEST(Drive, ReadBackEqualsWhatWasSimulated)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const WrittenDrive written = writeShortDrive(scratch);
  const io::Drive drive = io::readDrive(written.dir.string());
  ASSERT_EQ(drive.frames.size(), 4u);
  EXPECT_EQ(drive.info.class_names, written.world.classNames());
  EXPECT_EQ(drive.info.setting, "midday");
  EXPECT_EQ(drive.info.seed, 11u);
  const CameraModel& camera = drive.info.calibration.camera;
  EXPECT_EQ(camera.width, 160);
  EXPECT_DOUBLE_EQ(camera.distortion[0], written.parameters.camera.distortion[0]);
  EXPECT_TRUE(camera.camera_T_lidar.isApprox(written.parameters.rig.cameraTLidar(), 1e-8));
  for (std::size_t k = 0; k < 4; ++k) {
    const io::DriveFrame& f = drive.frames[k];
    const SimulatedFrame& s = written.frames[k];
    ASSERT_EQ(f.cloud->width, 29u);
    ASSERT_EQ(f.cloud->height, 59u);
    for (std::size_t i = 0; i < f.cloud->size(); ++i) {
      const auto& a = (*f.cloud)[i];
      const auto& b = s.scan.cloud[i];
      EXPECT_EQ(std::memcmp(&a.x, &b.x, 3 * sizeof(float)), 0);
      EXPECT_EQ(a.intensity, b.intensity);
    }
    EXPECT_EQ(f.labels, s.scan.labels);
    EXPECT_EQ(f.objects, s.scan.objects);
    EXPECT_EQ(f.instances, s.scan.instances);
    EXPECT_TRUE(sameImage(f.image, s.camera.image));
    EXPECT_TRUE(sameImage(f.label_image, s.camera.labels));
    EXPECT_TRUE(f.record.world_T_robot.isApprox(s.robot.world_T_robot, 1e-7));
    EXPECT_EQ(f.record.scan_pattern, k % 2);
    EXPECT_NEAR(f.record.odometry.x(), s.robot.odometry.x, 1e-7);
    EXPECT_TRUE(f.world_T_lidar.isApprox(s.world_T_lidar, 1e-7));
  }
  // The terrain map says what the world says.
  EXPECT_EQ(drive.terrain_map.classAt(0.0, 0.0), written.world.classAt(0.0f, 0.0f));
  EXPECT_EQ(drive.terrain_map.classAt(3.55, 1.0), written.world.classAt(3.55f, 1.0f));
  EXPECT_EQ(drive.terrain_map.classAt(-1000.0, 0.0), no_class);
  // So does the elevation raster, to the millimetre.
  ASSERT_TRUE(drive.elevation_map.has_value());
  const cv::Mat heights = rasterizeElevation(written.world, 0.1);
  ASSERT_EQ(drive.elevation_map->heights.size(), heights.size());
  EXPECT_TRUE(std::isnan(drive.elevation_map->heights.at<float>(0, 0)));
  for (int row = 0; row < heights.rows; ++row)
    for (int col = (row == 0 ? 1 : 0); col < heights.cols; ++col)
      ASSERT_NEAR(drive.elevation_map->heights.at<float>(row, col), heights.at<float>(row, col), 0.0005f) << row << ", " << col;
  EXPECT_TRUE(std::isnan(drive.elevation_map->heightAt(-1000.0, 0.0)));
}

TEST(Drive, BadOrCorruptElevationRastersAreRejected)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const WrittenDrive written = writeShortDrive(scratch);
  io::DriveWriter writer((written.dir / "again").string(), io::readDriveInfo(written.dir.string()), "# world\n");
  io::ElevationRaster bytes;
  bytes.heights = cv::Mat(2, 2, CV_8UC1, cv::Scalar(1));
  EXPECT_NE(errorMessage<InvalidParameter>([&] { writer.writeElevationMap(bytes); }).find("expected CV_32FC1 heights >= 0"),
            std::string::npos);
  io::ElevationRaster below;
  below.heights = cv::Mat(2, 2, CV_32FC1, cv::Scalar(-0.5f));
  EXPECT_NE(errorMessage<InvalidParameter>([&] { writer.writeElevationMap(below); }).find("height -0.5 m at row 0, column 0"), std::string::npos);
  // An 8-bit PNG where the 16-bit millimetres belong.
  fs::copy_file(written.dir / "terrain_map.png", written.dir / "elevation_map.png", fs::copy_options::overwrite_existing);
  EXPECT_NE(errorMessage<IoError>([&] { io::readDriveElevation(written.dir.string()); })
                .find("elevation_map.png: 1 channel(s) of depth 0; expected one 16-bit channel"),
            std::string::npos);
  fs::remove(written.dir / "elevation_map.yaml");
  EXPECT_FALSE(io::readDriveElevation(written.dir.string()).has_value());
}

TEST(Drive, LabelImageAgreesWithThePointLabelsProjected)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const WrittenDrive written = writeShortDrive(scratch);
  const io::Drive drive = io::readDrive(written.dir.string());
  const CameraModel& camera = drive.info.calibration.camera;
  int checked = 0, agree = 0;
  for (const io::DriveFrame& f : drive.frames)
    for (std::size_t i = 0; i < f.cloud->size(); ++i) {
      if (f.labels[i] == no_class)
        continue;
      const auto pixel = camera.projectLidar((*f.cloud)[i].getVector3fMap().cast<double>());
      if (!pixel || !camera.inImage(*pixel))
        continue;
      ++checked;
      agree += f.label_image.at<std::uint8_t>(static_cast<int>(pixel->y()), static_cast<int>(pixel->x())) == f.labels[i];
    }
  ASSERT_GT(checked, 500);
  // Disagreement only at class borders and where the camera sees past an object's edge.
  EXPECT_GT(static_cast<double>(agree) / checked, 0.95);
}

TEST(Drive, IncompleteOrCorruptDrivesAreRejected)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const WrittenDrive written = writeShortDrive(scratch);
  const fs::path yaml = written.dir / "drive.yaml";
  const std::string header = fileText(yaml);
  fs::remove(yaml);
  EXPECT_NE(errorMessage<IoError>([&] { io::readDriveInfo(written.dir.string()); }).find("incomplete drive"),
            std::string::npos);
  std::string broken = header;
  broken.replace(broken.find("rate_hz:"), 8, "rate_Hz:");
  std::ofstream(yaml) << broken;
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readDriveInfo(written.dir.string()); }).find("unknown key 'rate_Hz'"),
            std::string::npos);
  // An object class the drive does not have.
  std::string no_objects = header;
  no_objects.replace(no_objects.find("object_classes: [stone]"), 23, "object_classes: []");
  std::ofstream(yaml) << no_objects;
  const io::DriveInfo info = io::readDriveInfo(written.dir.string());
  const std::size_t obstacle_frame = static_cast<std::size_t>(
      std::find_if(written.frames.begin(), written.frames.end(),
                   [](const SimulatedFrame& f) { return *std::max_element(f.scan.objects.begin(), f.scan.objects.end()) >= 0; }) -
      written.frames.begin());
  ASSERT_LT(obstacle_frame, written.frames.size()) << "the short drive sees its box";
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readDriveFrame(info, obstacle_frame); })
                .find("has object 0; the drive has 0 object classes"),
            std::string::npos);
  std::ofstream(yaml) << header;
  std::ofstream(written.dir / "frames.csv", std::ios::app) << "7,0,0,0,0,1,0,0,0,0,0,0,x.pcd,,,0\n";
  EXPECT_NE(errorMessage<InvalidInput>([&] { io::readDriveInfo(written.dir.string()); }).find("frames.csv:6: frame index 7; expected 4"),
            std::string::npos);
}

/** readDriveInfo's message for the shipped drive's header and frame table with `from` replaced
 * by `to` in one of them (issue 15: each was accepted although wrong). */
std::string
damagedDriveError(const std::string& file, const std::string& from, const std::string& to)
{
  const fs::path shipped = fs::path(PCL_TERRAIN_SAMPLES_DIR) / "drives" / "campus_default";
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  for (const char* name : {"drive.yaml", "frames.csv"}) {
    std::string text = fileText(shipped / name);
    if (file == name) {
      const std::size_t at = text.find(from);
      if (at == std::string::npos)
        return "'" + from + "' not found in " + name;
      text.replace(at, from.size(), to);
    }
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  return errorMessage<InvalidInput>([&] { io::readDriveInfo(dir.string()); });
}

TEST(Drive, WrongValuesInTheHeaderAreRejectedNamingTheLine)
{
  EXPECT_NE(damagedDriveError("drive.yaml", "rate_hz: 8", "rate_hz: 0").find("drive.yaml:9: rate_hz = 0; expected a finite rate > 0"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "rate_hz: 8", "rate_hz: .nan").find("rate_hz = nan; expected a finite rate > 0"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "setting: midday", "setting: noon")
                .find("drive.yaml:7: setting 'noon'; expected morning, midday, dusk or night"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "min_range_m: 0.1", "min_range_m: -1")
                .find("min_range_m = -1, max_range_m = 16; expected 0 <= min_range_m < max_range_m, finite"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "translation: [0.3, 0, 0.5]", "translation: [.nan, 0, 0.5]")
                .find("'robot_T_lidar' holds a NaN or infinite value; expected finite numbers"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "seed: 1", "seed: 1\ncolour: red")
                .find("drive.yaml:9: unknown key 'colour'; expected one of format_version, generator"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("drive.yaml", "  rows: 59", "  rows: 59\n  range: 3")
                .find("unknown key 'range'; expected one of rows, columns, min_range_m, max_range_m, robot_T_lidar"),
            std::string::npos);
}

TEST(Drive, NonFiniteOrZeroPosesInTheFrameTableAreRejectedNamingTheLine)
{
  EXPECT_NE(damagedDriveError("frames.csv", "0,0,11,0,0,1,0,0,0", "0,0,nan,0,0,1,0,0,0")
                .find("frames.csv:2: field 3 'nan' is not finite; expected a finite stamp, pose and odometry"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("frames.csv", "0,0,11,0,0,1,0,0,0", "0,inf,11,0,0,1,0,0,0").find("frames.csv:2: field 2 'inf'"),
            std::string::npos);
  EXPECT_NE(damagedDriveError("frames.csv", "0,0,11,0,0,1,0,0,0", "0,0,11,0,0,0,0,0,0")
                .find("frames.csv:2: orientation (qw qx qy qz) = (0 0 0 0) has norm 0; expected a unit quaternion"),
            std::string::npos);
}

TEST(Drive, FrameTableWithoutScanPatternsReadsAsPatternZero)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const WrittenDrive written = writeShortDrive(scratch);
  std::istringstream table(fileText(written.dir / "frames.csv"));
  std::ostringstream old;
  for (std::string line; std::getline(table, line);)
    old << line.substr(0, line.rfind(',')) << "\n"; // drop the last column
  std::ofstream(written.dir / "frames.csv") << old.str();
  const io::DriveInfo info = io::readDriveInfo(written.dir.string());
  ASSERT_EQ(info.frames.size(), 4u);
  for (const io::DriveFrameRecord& r : info.frames)
    EXPECT_EQ(r.scan_pattern, 0u);
}

TEST(DefaultDrive, ShippedDriveReadsWithImagesEveryTwelfthFrame)
{
  const io::Drive drive = io::readDrive(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default");
  ASSERT_EQ(drive.frames.size(), 43u);
  const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  EXPECT_EQ(drive.info.class_names, world.classNames());
  std::vector<int> class_points(drive.info.class_names.size(), 0);
  for (const io::DriveFrame& f : drive.frames) {
    EXPECT_EQ(f.image.empty(), f.record.index % 12 != 0) << f.record.index;
    for (const int label : f.labels)
      if (label != no_class)
        ++class_points[static_cast<std::size_t>(label)];
  }
  // The drive crosses from asphalt onto cobblestones beside the lawn.
  EXPECT_GT(class_points[0], 5000);
  EXPECT_GT(class_points[1], 5000);
  EXPECT_GT(class_points[2], 1000);
}

} // namespace
