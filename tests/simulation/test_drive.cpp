// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <sample_worlds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/simulated_drive.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

using pcl_terrain_test::worlds_dir;

fs::path
freshDirectory(const std::string& name)
{
  const fs::path dir = fs::temp_directory_path() / ("pcl_terrain_test_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string
fileBytes(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/** Every regular file under `dir` by relative path, with its bytes. */
std::map<std::string, std::string>
treeBytes(const fs::path& dir)
{
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = fileBytes(entry.path());
  return files;
}

/** A LiDAR with two scan patterns like the FX6's: the regular grid and its rows mirrored. */
LidarModel
twoPatternLidar()
{
  LidarModel model = LidarModel::angularGrid();
  std::vector<Eigen::Vector3f> mirrored(model.directions.size());
  for (int row = 0; row < model.rows; ++row)
    for (int col = 0; col < model.columns; ++col)
      mirrored[static_cast<std::size_t>(row * model.columns + col)] =
          model.directions[static_cast<std::size_t>((model.rows - 1 - row) * model.columns + col)];
  model.extra_patterns = {mirrored};
  return model;
}

/** A short drive simulated in memory and written with DriveWriter. */
struct WrittenDrive {
  fs::path dir;
  World world;
  std::vector<SimulatedFrame> frames;
  DriveSimulationParameters parameters;
};

WrittenDrive
writeShortDrive(const std::string& name)
{
  WrittenDrive out;
  out.dir = freshDirectory(name);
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
  const WrittenDrive written = writeShortDrive("roundtrip");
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
  const WrittenDrive written = writeShortDrive("elevation_bad");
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

TEST(RasterizeElevation, ObstacleTopsAboveTheLocalGroundByHand)
{
  World world = World::flat(0);
  world.map_min = {0.0f, 0.0f};
  world.map_max = {4.0f, 2.0f};
  // A plateau 0.3 m high over x ≥ 2 with a 1 m box on it, turned 90° (a square: the same
  // footprint); a post of radius 0.4 m and 0.5 m height on the ground at (1, 1).
  Elevation plateau;
  plateau.polygon = {{2, -1}, {5, -1}, {5, 3}, {2, 3}};
  plateau.height_m = 0.3f;
  world.elevations = {plateau};
  Obstacle box;
  box.centre = {3.0f, 1.0f};
  box.size = {1.0f, 0.6f};
  box.yaw_rad = 1.5707963f; // 0.6 along x, 1.0 along y: covers x ∈ [2.7, 3.3], y ∈ [0.5, 1.5]
  box.z_min_m = 0.3f;
  box.z_max_m = 1.3f;
  Obstacle post;
  post.shape = Shape::cylinder;
  post.centre = {1.0f, 1.0f};
  post.size = {0.4f, 0.0f};
  post.z_max_m = 0.5f;
  Obstacle roof; // 1.2 m above the ground, over the post: an overhang that does not count
  roof.centre = {1.0f, 1.0f};
  roof.size = {2.0f, 2.0f};
  roof.z_min_m = 1.2f;
  roof.z_max_m = 1.4f;
  world.obstacles = {box, post, roof};
  world.finalize();
  const cv::Mat heights = rasterizeElevation(world, 0.5);
  ASSERT_EQ(heights.type(), CV_32FC1);
  ASSERT_EQ(heights.cols, 8);
  ASSERT_EQ(heights.rows, 4);
  // Cell centres lie at 0.25 + 0.5 k; row 0 is the north row.
  const auto at = [&](double x, double y) { return heights.at<float>(3 - static_cast<int>(y / 0.5), static_cast<int>(x / 0.5)); };
  EXPECT_NEAR(at(2.75, 0.75), 1.0f, 1e-6f); // the box's 1.3 m top above the plateau's 0.3 m
  EXPECT_NEAR(at(3.25, 1.25), 1.0f, 1e-6f);
  EXPECT_EQ(at(2.25, 0.75), 0.0f);          // x = 2.25 < 2.7: beside the box, the plateau is height 0
  EXPECT_EQ(at(3.25, 1.75), 0.0f);          // y = 1.75 > 1.5
  EXPECT_EQ(at(0.75, 0.75), 0.5f);          // 0.354 m from the post's axis
  EXPECT_EQ(at(1.25, 1.25), 0.5f);
  EXPECT_EQ(at(0.25, 0.75), 0.0f);          // 0.79 m away, under the roof only
  // With a clearance above the roof's 1.2 m it stands like the others.
  const cv::Mat low_clearance = rasterizeElevation(world, 0.5, 1.5f);
  EXPECT_NEAR(low_clearance.at<float>(3 - 1, 0), 1.4f, 1e-6f); // (0.25, 0.75) under the roof
  EXPECT_NE(errorMessage<InvalidParameter>([&] { rasterizeElevation(world, 0.0); }).find("resolution_m = 0; expected > 0"),
            std::string::npos);
}

TEST(Drive, LabelImageAgreesWithThePointLabelsProjected)
{
  const WrittenDrive written = writeShortDrive("projection");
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
  const WrittenDrive written = writeShortDrive("corrupt");
  const fs::path yaml = written.dir / "drive.yaml";
  const std::string header = fileBytes(yaml);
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

namespace {

/** readDriveInfo's message for the shipped drive's header and frame table with `from` replaced
 * by `to` in one of them (issue 15: each was accepted although wrong). */
std::string
damagedDriveError(const std::string& file, const std::string& from, const std::string& to)
{
  const fs::path shipped = fs::path(PCL_TERRAIN_SAMPLES_DIR) / "drives" / "campus_default";
  const fs::path dir = fs::temp_directory_path() / ("pcl_terrain_damaged_drive_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : {"drive.yaml", "frames.csv"}) {
    std::string text = fileBytes(shipped / name);
    if (file == name) {
      const std::size_t at = text.find(from);
      if (at == std::string::npos)
        return "'" + from + "' not found in " + name;
      text.replace(at, from.size(), to);
    }
    std::ofstream(dir / name, std::ios::binary) << text;
  }
  const std::string message = errorMessage<InvalidInput>([&] { io::readDriveInfo(dir.string()); });
  fs::remove_all(dir);
  return message;
}

} // namespace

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

TEST(DriveSimulator, AlternatesScanPatternsFrameByFrame)
{
  const World world = io::readWorld(worlds_dir + "two_patches.yaml");
  DriveSimulationParameters parameters;
  parameters.frames = 4;
  parameters.with_camera = false;
  parameters.lidar = twoPatternLidar();
  DriveSimulator simulator(world, Trajectory({{0.0, 0.0}, {5.0, 0.0}}, false), parameters);
  const LidarSimulator lidar(world, parameters.lidar);
  for (std::size_t k = 0; k < 4; ++k) {
    const SimulatedFrame frame = simulator.next();
    EXPECT_EQ(frame.scan_pattern, k % 2);
    // The same scan as the LiDAR alone with that pattern, pose and seed.
    const LidarScan alone = lidar.scan(frame.world_T_lidar.cast<float>(), deriveSeed(parameters.seed, k, 2), k % 2);
    EXPECT_EQ(std::memcmp(frame.scan.cloud.points.data(), alone.cloud.points.data(),
                          alone.cloud.size() * sizeof(pcl::PointXYZI)),
              0);
  }
  EXPECT_NE(errorMessage<InvalidParameter>([&] { lidar.scan(Eigen::Isometry3f::Identity(), 1, 2); })
                .find("pattern = 2; expected < 2"),
            std::string::npos);
}

TEST(Drive, FrameTableWithoutScanPatternsReadsAsPatternZero)
{
  const WrittenDrive written = writeShortDrive("old_frames_csv");
  std::istringstream table(fileBytes(written.dir / "frames.csv"));
  std::ostringstream old;
  for (std::string line; std::getline(table, line);)
    old << line.substr(0, line.rfind(',')) << "\n"; // drop the last column
  std::ofstream(written.dir / "frames.csv") << old.str();
  const io::DriveInfo info = io::readDriveInfo(written.dir.string());
  ASSERT_EQ(info.frames.size(), 4u);
  for (const io::DriveFrameRecord& r : info.frames)
    EXPECT_EQ(r.scan_pattern, 0u);
}

TEST(SimulateCommand, TwoRunsWithTheSameSeedAreByteIdentical)
{
  const std::string tool = PCL_TERRAIN_TOOL;
  if (tool.empty())
    GTEST_SKIP() << "the pcl_terrain tool is not built";
  const fs::path a = freshDirectory("simulate_a"), b = freshDirectory("simulate_b"), c = freshDirectory("simulate_c");
  auto run = [&](const fs::path& out, int seed) {
    const std::string command = "\"" + tool + "\" simulate \"" + worlds_dir + "campus_loop.yaml\" --frames 3 --seed " +
                                std::to_string(seed) + " --setting dusk -o \"" + out.string() + "\" > /dev/null";
    return std::system(command.c_str());
  };
  ASSERT_EQ(run(a, 5), 0);
  ASSERT_EQ(run(b, 5), 0);
  ASSERT_EQ(run(c, 6), 0);
  const auto files_a = treeBytes(a), files_b = treeBytes(b), files_c = treeBytes(c);
  EXPECT_EQ(files_a.size(), 8u + 3u * 3u); // 8 drive files with elevation_map.png + .yaml
  EXPECT_TRUE(files_a == files_b);
  EXPECT_NE(files_a.at("frames/000001.pcd"), files_c.at("frames/000001.pcd"));
  const io::Drive drive = io::readDrive(a.string());
  EXPECT_EQ(drive.frames.size(), 3u);
  EXPECT_EQ(drive.info.setting, "dusk");
  EXPECT_EQ(drive.info.calibration.lidar_columns, 29);
}

TEST(SimulateCommand, BadWorldFileExitsWithOneAndNamesTheLine)
{
  const std::string tool = PCL_TERRAIN_TOOL;
  if (tool.empty())
    GTEST_SKIP() << "the pcl_terrain tool is not built";
  const fs::path dir = freshDirectory("simulate_bad");
  fs::create_directories(dir);
  const fs::path world = dir / "bad.yaml";
  std::ofstream(world) << "default_class: asphalt\nregions:\n  - class: lava\n    rectangle: [0, 0, 1, 1]\n";
  const std::string command = "\"" + tool + "\" simulate \"" + world.string() + "\" -o \"" + (dir / "out").string() +
                              "\" > \"" + (dir / "log.txt").string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(fileBytes(dir / "log.txt").find(world.string() + ":3: unknown class 'lava'"), std::string::npos);
}

TEST(SimulateCommand, AMapResolutionBeyondTheRasterBudgetExitsWithOneBeforeWriting)
{
  // A 2 km map at 1 cm: 4e10 cells, a 40 GB terrain map (issue 15: 1 km at 1 cm asked 10 GB).
  const std::string tool = PCL_TERRAIN_TOOL;
  if (tool.empty())
    GTEST_SKIP() << "the pcl_terrain tool is not built";
  const fs::path dir = freshDirectory("simulate_budget");
  fs::create_directories(dir);
  const fs::path world = dir / "wide.yaml";
  std::ofstream(world) << "default_class: asphalt\nregions:\n  - {class: grass, rectangle: [0, 0, 4, 4]}\n"
                          "trajectory:\n  waypoints: [[0, 2], [10, 2]]\nmap: {min: [0, 0], max: [2000, 2000]}\n";
  const std::string command = "\"" + tool + "\" simulate \"" + world.string() + "\" --map-resolution 0.01 -o \"" +
                              (dir / "out").string() + "\" > \"" + (dir / "log.txt").string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string log = fileBytes(dir / "log.txt");
  EXPECT_NE(log.find("map resolution 0.01 m over the map of " + world.string() +
                     ": a raster of 200000 x 200000 cells of 5 bytes needs 2e+11 bytes"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("bytes; the budget is 2147483648 bytes (shrink the extent or coarsen the resolution)"),
            std::string::npos)
      << log;
  EXPECT_FALSE(fs::exists(dir / "out" / "drive.yaml"));
  EXPECT_FALSE(fs::exists(dir / "out" / "frames"));
}

} // namespace

namespace {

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
