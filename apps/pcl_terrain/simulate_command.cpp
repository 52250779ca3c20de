// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain simulate`: a world file → a labelled drive (FX6 scans, camera images, poses).

#include "command.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_lidar_model.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/simulated_drive.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>
#include <pcl_terrain/simulation/random_objects.h>

#include <chrono>
#include <cmath>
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
  io::WorldReadOptions world_options;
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

void
runSimulate(const SimulateOptions& options)
{
  simulation::World world = io::readWorld(options.world_file, options.world_options);
  simulation::placeRandomObjects(world, options.seed);
  const simulation::Lighting lighting = simulation::parseLighting(options.setting);

  if (options.trajectory_file.empty() && world.waypoints.size() < 2)
    PCL_TERRAIN_THROW(InvalidInput, options.world_file << ": the world has no trajectory; give --trajectory FILE");
  simulation::Trajectory trajectory = options.trajectory_file.empty() ? simulation::worldTrajectory(world)
                                                                      : io::readTrajectory(options.trajectory_file, false);

  simulation::DriveSimulationParameters parameters;
  parameters.robot.rate_hz = options.rate_hz;
  parameters.robot.speed_mps = options.speed_mps > 0.0 ? options.speed_mps : world.speed_mps;
  parameters.lidar = fx6::simulatedLidarModel();
  parameters.with_camera = !options.no_camera;
  parameters.image_every = options.image_every;
  parameters.lighting = lighting;
  parameters.camera_threads = options.threads;
  parameters.seed = options.seed;
  parameters.frames = options.frames;
  if (options.duration_s > 0.0)
    parameters.frames = static_cast<std::size_t>(std::floor(options.duration_s * options.rate_hz)) + 1;
  simulation::DriveSimulator simulator(world, std::move(trajectory), parameters);

  const std::size_t count = simulator.frameCount();
  std::cout << "Simulating " << count << " frames of " << options.world_file << " (" << simulation::lightingName(lighting)
            << ", seed " << options.seed << ", " << options.rate_hz << " Hz, "
            << (parameters.with_camera ? "LiDAR + camera" : "LiDAR only") << ") into " << options.output_dir << "/\n"
            << std::flush;
  const auto start = std::chrono::steady_clock::now();
  std::size_t valid_points = 0;
  const auto progress = [&](const simulation::SimulatedFrame& frame) {
    for (const int label : frame.scan.labels)
      valid_points += label != no_class;
    if ((frame.index + 1) % 25 != 0 && frame.index + 1 != count)
      return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Eigen::Vector3d p = frame.robot.world_T_robot.translation();
    std::cout << "  [" << frame.index + 1 << "/" << count << "] t = " << std::fixed << std::setprecision(2)
              << frame.robot.stamp_s << " s at (" << std::setprecision(1) << p.x() << ", " << p.y()
              << ") m, odometry error " << std::setprecision(2)
              << std::hypot(frame.robot.odometry.x - frame.robot.true_pose.x, frame.robot.odometry.y - frame.robot.true_pose.y)
              << " m; " << std::setprecision(1) << (frame.index + 1) / std::max(elapsed, 1e-9) << " frames/s, "
              << std::setprecision(2) << elapsed / std::max(frame.robot.stamp_s + 1.0 / options.rate_hz, 1e-9)
              << " x real time\n"
              << std::defaultfloat << std::flush;
  };
  io::SimulatedDriveOptions drive;
  drive.map_resolution_m = options.map_resolution_m;
  drive.generator = std::string("pcl_terrain simulate ") + PCL_TERRAIN_VERSION;
  // The overrides change the world beyond its text (world.yaml): the drive records them here.
  if (!options.world_options.ground_photos_root.empty())
    drive.generator += " --ground-photos " + options.world_options.ground_photos_root;
  if (!options.world_options.ground_photos_subset.empty())
    drive.generator += " --ground-photos-subset " + options.world_options.ground_photos_subset;
  drive.world_name = options.world_file;
  io::writeSimulatedDrive(options.output_dir, world, io::readTextFile(options.world_file, "the world file"), simulator, drive, progress);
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
  sim->add_option("--ground-photos", options->world_options.ground_photos_root,
                  "Folder of class folders of photographs: replaces the world's ground_photos.root")
      ->check(CLI::ExistingDirectory);
  sim->add_option("--ground-photos-subset", options->world_options.ground_photos_subset,
                  "Photos of each folder by sorted index: all, even or odd (replaces ground_photos.subset)")
      ->check(CLI::IsMember({"all", "even", "odd"}));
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
  pcl_terrain simulate samples/worlds/campus_loop_photos.yaml --ground-photos ~/data/deep-pavements/images \
      --ground-photos-subset odd --setting night -o out/photos_night
  pcl_terrain grid out/campus_midday/frames --labels out/campus_midday/label_map.yaml --sequence -o out/grid)");
  sim->callback([options] { runSimulate(*options); });
}

const bool simulate_registered = registerCommand("simulate", &setupSimulate);

} // namespace
} // namespace pcl_terrain::apps
