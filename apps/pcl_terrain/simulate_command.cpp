// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain simulate`: a world file → a labelled drive (FX6 scans, camera images, poses).

#include "command.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>
#include <pcl_terrain/simulation/random_objects.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <future>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

struct SimulateOptions {
  std::string world_file;
  std::string trajectory_file;
  std::string output_dir;
  std::string setting{"midday"};
  std::uint32_t seed{1};
  std::size_t frames{0};
  double duration_s{0.0};
  double rate_hz{8.0};
  double speed_mps{0.0};
  double map_resolution_m{0.05};
  std::size_t image_every{1};
  unsigned threads{2};
  bool no_camera{false};
};

/** The FX6's 29 × 59 beam directions in laser3d, from the grabber's mirror model: XY pattern 0,
 * and pattern 1 that the sensor alternates with it frame by frame. */
simulation::LidarModel
fx6LidarModel()
{
  const fx6::ScanGeometry geometry;
  simulation::LidarModel model;
  model.rows = static_cast<int>(fx6::rows);
  model.columns = static_cast<int>(fx6::columns);
  auto directions = [&](unsigned frame_index) {
    const fx6::ScanPattern pattern(geometry, frame_index, geometry.synthesizeXyRecords(frame_index));
    std::vector<Eigen::Vector3f> by_cell(static_cast<std::size_t>(model.rows * model.columns), Eigen::Vector3f::UnitX());
    for (std::size_t i = 0; i < pattern.cells().size(); ++i)
      by_cell[pattern.cells()[i]] = pattern.directions()[i].normalized();
    return by_cell;
  };
  model.directions = directions(0);
  model.extra_patterns = {directions(1)};
  return model;
}

std::string
readText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void
runSimulate(const SimulateOptions& options)
{
  simulation::World world = io::readWorld(options.world_file);
  simulation::placeRandomObjects(world, options.seed);
  const simulation::Lighting lighting = simulation::parseLighting(options.setting);

  std::vector<Eigen::Vector2d> waypoints;
  bool closed = world.closed_loop;
  if (!options.trajectory_file.empty()) {
    closed = false;
  }
  else {
    if (world.waypoints.size() < 2)
      PCL_TERRAIN_THROW(InvalidInput, options.world_file << ": the world has no trajectory; give --trajectory FILE");
    for (const Eigen::Vector2f& w : world.waypoints)
      waypoints.push_back(w.cast<double>());
  }
  simulation::Trajectory trajectory = options.trajectory_file.empty()
                                          ? simulation::Trajectory(waypoints, closed)
                                          : io::readTrajectory(options.trajectory_file, false);

  simulation::DriveSimulationParameters parameters;
  parameters.robot.rate_hz = options.rate_hz;
  parameters.robot.speed_mps = options.speed_mps > 0.0 ? options.speed_mps : world.speed_mps;
  parameters.lidar = fx6LidarModel();
  parameters.with_camera = !options.no_camera;
  parameters.image_every = options.image_every;
  parameters.lighting = lighting;
  parameters.camera_threads = options.threads;
  parameters.seed = options.seed;
  parameters.frames = options.frames;
  if (options.duration_s > 0.0)
    parameters.frames = static_cast<std::size_t>(std::floor(options.duration_s * options.rate_hz)) + 1;
  simulation::DriveSimulator simulator(world, std::move(trajectory), parameters);

  io::DriveInfo info;
  info.class_names = world.classNames();
  info.object_classes = world.object_classes;
  info.setting = simulation::lightingName(lighting);
  info.seed = options.seed;
  info.rate_hz = options.rate_hz;
  info.generator = std::string("pcl_terrain simulate ") + PCL_TERRAIN_VERSION;
  info.calibration.lidar_rows = parameters.lidar.rows;
  info.calibration.lidar_columns = parameters.lidar.columns;
  info.calibration.min_range_m = parameters.lidar.min_range_m;
  info.calibration.max_range_m = parameters.lidar.max_range_m;
  info.calibration.robot_T_lidar = simulator.parameters().rig.robot_T_lidar;
  info.calibration.has_camera = parameters.with_camera;
  info.calibration.camera = simulator.camera();
  // Before anything is written: a 1 km map at 1 cm would ask for 10 GB.
  const Eigen::Vector2d map_size = (world.map_max - world.map_min).cast<double>() / options.map_resolution_m;
  // Per cell: the class byte and the float height of the two true rasters.
  io::requireRasterBudget(std::ceil(map_size.x()), std::ceil(map_size.y()), 1 + sizeof(float), io::default_raster_budget_bytes,
                          "--map-resolution " + std::to_string(options.map_resolution_m) + " over the map of " +
                              options.world_file);
  io::DriveWriter writer(options.output_dir, info, readText(options.world_file));

  io::TerrainRaster raster;
  raster.classes = simulation::rasterizeTerrain(world, options.map_resolution_m);
  raster.resolution_m = options.map_resolution_m;
  raster.origin_m = world.map_min.cast<double>();
  raster.class_names = info.class_names;
  writer.writeTerrainMap(raster);
  io::ElevationRaster elevation;
  elevation.heights = simulation::rasterizeElevation(world, options.map_resolution_m);
  elevation.resolution_m = raster.resolution_m;
  elevation.origin_m = raster.origin_m;
  writer.writeElevationMap(elevation);

  const std::size_t count = simulator.frameCount();
  std::cout << "Simulating " << count << " frames of " << options.world_file << " (" << info.setting << ", seed "
            << options.seed << ", " << options.rate_hz << " Hz, " << (parameters.with_camera ? "LiDAR + camera" : "LiDAR only")
            << ") into " << options.output_dir << "/\n"
            << std::flush;
  const auto start = std::chrono::steady_clock::now();
  std::size_t valid_points = 0;
  // The next frame is simulated while the current one is written (PNG encoding is about a third
  // of the time with images): one more thread, the same bytes.
  std::future<simulation::SimulatedFrame> pending = std::async(std::launch::async, [&] { return simulator.next(); });
  for (std::size_t k = 0; k < count; ++k) {
    simulation::SimulatedFrame frame = pending.get();
    if (!simulator.done())
      pending = std::async(std::launch::async, [&] { return simulator.next(); });
    io::DriveFrame out;
    out.record.index = frame.index;
    out.record.stamp_s = frame.robot.stamp_s;
    out.record.world_T_robot = frame.robot.world_T_robot;
    out.record.odometry = Eigen::Vector3d(frame.robot.odometry.x, frame.robot.odometry.y, frame.robot.odometry.yaw);
    out.record.scan_pattern = frame.scan_pattern;
    out.cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(std::move(frame.scan.cloud));
    out.labels = std::move(frame.scan.labels);
    out.objects = std::move(frame.scan.objects);
    out.instances = std::move(frame.scan.instances);
    out.image = frame.camera.image; // empty between every image_every-th frame
    out.label_image = frame.camera.labels;
    writer.writeFrame(out);
    for (const int label : out.labels)
      valid_points += label != no_class;
    if ((frame.index + 1) % 25 == 0 || frame.index + 1 == count) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Eigen::Vector3d p = frame.robot.world_T_robot.translation();
      std::cout << "  [" << frame.index + 1 << "/" << count << "] t = " << std::fixed << std::setprecision(2)
                << frame.robot.stamp_s << " s at (" << std::setprecision(1) << p.x() << ", " << p.y()
                << ") m, odometry error " << std::setprecision(2)
                << std::hypot(frame.robot.odometry.x - frame.robot.true_pose.x,
                              frame.robot.odometry.y - frame.robot.true_pose.y)
                << " m; " << std::setprecision(1) << (frame.index + 1) / std::max(elapsed, 1e-9) << " frames/s, "
                << std::setprecision(2) << elapsed / std::max(frame.robot.stamp_s + 1.0 / options.rate_hz, 1e-9)
                << " x real time\n"
                << std::defaultfloat << std::flush;
    }
  }
  writer.finish();
  std::cout << "Wrote " << count << " frames (" << valid_points << " labelled points) to " << options.output_dir
            << "/: drive.yaml, frames.csv, frames/, terrain_map.png, elevation_map.png, world.yaml, label_map.yaml\n";
}

void
setupSimulate(CLI::App& app)
{
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* sim = app.add_subcommand("simulate", "A world file → a labelled drive: FX6 scans, camera images, poses");
  sim->add_option("world", options->world_file, "World file (YAML, docs/simulation.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sim->add_option("-o,--output", options->output_dir, "Drive directory (created if missing)")->required();
  sim->add_option("--trajectory", options->trajectory_file,
                  "Waypoints, one 'x,y' per line (default: the world's trajectory)")
      ->check(CLI::ExistingFile);
  sim->add_option("--setting", options->setting, "Lighting: morning, midday, dusk or night (§4.6)")
      ->capture_default_str()
      ->check(CLI::IsMember({"morning", "midday", "dusk", "night"}));
  sim->add_option("--seed", options->seed, "Seed of every random draw")->capture_default_str();
  auto* frames = sim->add_option("--frames", options->frames, "Number of frames (default: the whole trajectory)")
                     ->check(CLI::PositiveNumber);
  sim->add_option("--duration", options->duration_s, "Seconds to simulate instead of --frames")
      ->check(CLI::PositiveNumber)
      ->excludes(frames);
  sim->add_option("--rate", options->rate_hz, "Frame rate, Hz (FX6: 8 or 16)")
      ->capture_default_str()
      ->check(CLI::IsMember({8.0, 16.0}));
  sim->add_option("--speed", options->speed_mps, "Robot speed, m/s (default: the world's)")->check(CLI::PositiveNumber);
  sim->add_option("--map-resolution", options->map_resolution_m, "Cell side of terrain_map.png, metres")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  sim->add_option("--image-every", options->image_every,
                  "Write the camera image of every n-th frame only (smaller drives; others have no image)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sim->add_option("--threads", options->threads,
                  "Threads rendering each camera image (the images do not depend on it); writing runs on one more")
      ->capture_default_str()
      ->check(CLI::Range(1u, 64u));
  sim->add_flag("--no-camera", options->no_camera, "LiDAR only: no images (over 100x faster, see docs/simulation.md)");
  sim->footer(R"(Writes DRIVE/drive.yaml (classes, calibration, setting, seed), frames.csv (true pose,
odometry and scan pattern per frame), frames/NNNNNN.pcd (29 x 59 organized cloud with the true
class and, for obstacle points, the object class per point),
frames/NNNNNN.png + NNNNNN_labels.png (camera image and class per pixel), terrain_map.png/.yaml
(the true terrain map), elevation_map.png/.yaml (the true height of obstacles above the ground,
millimetres), world.yaml and label_map.yaml. Format: docs/simulation.md, "Drive format".
The same world, options and seed give byte-identical drives.

Examples:
  pcl_terrain simulate samples/worlds/campus_loop.yaml -o out/campus_midday
  pcl_terrain simulate samples/worlds/campus_loop.yaml --setting night --seed 3 --duration 30 -o out/night
  pcl_terrain simulate samples/worlds/calibration_boards.yaml --frames 5 -o out/calibration
  pcl_terrain grid out/campus_midday/frames --labels out/campus_midday/label_map.yaml --sequence -o out/grid)");
  sim->callback([options] { runSimulate(*options); });
}

const bool registered = registerCommand(&setupSimulate);

} // namespace
} // namespace pcl_terrain::apps
