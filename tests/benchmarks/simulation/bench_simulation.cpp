// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Simulated frames per second on the campus loop: LiDAR only, and LiDAR + camera per lighting.
// The stock alternative (simulation::scanScene, the flat synthetic scene) runs side by side as
// the floor of what one scan costs.

#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/drive_simulator.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;

const World&
campus()
{
  static const World world = io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop.yaml");
  return world;
}

Trajectory
loop()
{
  std::vector<Eigen::Vector2d> waypoints;
  for (const auto& w : campus().waypoints)
    waypoints.push_back(w.cast<double>());
  return Trajectory(waypoints, true);
}

/** The campus loop with deep-pavements' photographs on the ground (null without the data). */
const World*
campusPhotos()
{
  static const std::unique_ptr<World> world = []() -> std::unique_ptr<World> {
    const std::string photos = std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/deep-pavements/images";
    if (!std::filesystem::is_directory(photos))
      return nullptr;
    io::WorldReadOptions options;
    options.ground_photos_root = photos;
    return std::make_unique<World>(
        io::readWorld(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/worlds/campus_loop_photos.yaml", options));
  }();
  return world.get();
}

/** Frames of a lap, simulated one after another (the simulator restarts after a lap). */
void
simulateDrive(benchmark::State& state, DriveSimulationParameters p, const World& world = campus())
{
  auto simulator = std::make_unique<DriveSimulator>(world, loop(), p);
  for (auto _ : state) {
    if (simulator->done())
      simulator = std::make_unique<DriveSimulator>(world, loop(), p);
    SimulatedFrame frame = simulator->next();
    benchmark::DoNotOptimize(frame.scan.cloud.points.data());
    benchmark::DoNotOptimize(frame.camera.image.data);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // Seconds of computing per second of driving: below 1 the simulation is faster than the drive.
  state.counters["x_real_time"] = benchmark::Counter(static_cast<double>(state.iterations()) / p.robot.rate_hz,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

DriveSimulationParameters
parameters(bool camera, Lighting lighting)
{
  DriveSimulationParameters p;
  p.with_camera = camera;
  p.lighting = lighting;
  return p;
}

void
BM_LidarOnly(benchmark::State& state)
{
  simulateDrive(state, parameters(false, Lighting::midday));
}
BENCHMARK(BM_LidarOnly)->Unit(benchmark::kMicrosecond);

void
BM_LidarAndCamera(benchmark::State& state)
{
  simulateDrive(state, parameters(true, static_cast<Lighting>(state.range(0))));
}
BENCHMARK(BM_LidarAndCamera)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->ArgName("lighting")->Unit(benchmark::kMillisecond);

/** As BM_LidarAndCamera with real photographs on the ground (campus_loop_photos.yaml). */
void
BM_LidarAndCameraPhotos(benchmark::State& state)
{
  if (campusPhotos() == nullptr) {
    state.SkipWithError("deep-pavements not found under PCL_TERRAIN_SHARED_DATA_DIR");
    return;
  }
  simulateDrive(state, parameters(true, static_cast<Lighting>(state.range(0))), *campusPhotos());
}
BENCHMARK(BM_LidarAndCameraPhotos)->Arg(1)->Arg(3)->ArgName("lighting")->Unit(benchmark::kMillisecond);

/** The FX6 at 16 Hz with the camera at 8 Hz (every 2nd frame), midday, on `threads` render threads. */
void
BM_Fx6At16HzCameraAt8Hz(benchmark::State& state)
{
  DriveSimulationParameters p = parameters(true, Lighting::midday);
  p.robot.rate_hz = 16.0;
  p.image_every = 2;
  p.camera_threads = static_cast<unsigned>(state.range(0));
  simulateDrive(state, p);
}
BENCHMARK(BM_Fx6At16HzCameraAt8Hz)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

void
BM_ScanSceneFlat(benchmark::State& state)
{
  const SyntheticScene scene = SyntheticScene::campusPatch();
  AngularScanOptions options;
  for (auto _ : state) {
    ++options.seed;
    SyntheticFrame frame = scanScene(scene, options);
    benchmark::DoNotOptimize(frame.cloud.points.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ScanSceneFlat)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
