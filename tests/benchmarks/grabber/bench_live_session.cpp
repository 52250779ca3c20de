// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// `pcl_terrain live`'s budget (issue 14): at 16 Hz the pipeline worker has 62.5 ms per frame.
// BM_LiveWorker: the worker's work per frame — the simulated camera's image where one is due
// (simulatedCameraImages(), every 8th frame as in the drives, or every frame as before) and
// SpatioTemporalPipeline::process() — over 64 frames the simulated FX6 delivered in the bundled
// drive's world; items/s is the frame rate one core sustains. BM_LiveSession16Hz: a whole
// LiveSession on the real-time simulated FX6 at 16 Hz with the camera and an off-screen view
// (SceneRenderer, 960 × 720, follow) of every 8th frame, for 6 s; the counters are what it
// received, processed and dropped, and the process's CPU share.

#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/live_session.h>
#include <pcl_terrain/grabber/source.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace pcl_terrain;

const std::string samples = PCL_TERRAIN_SAMPLES_DIR;

[[noreturn]] void
fail(const std::string& what)
{
  std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: %s\n", what.c_str());
  std::abort();
}

fx6::SimulatedWorld
world()
{
  static const fx6::SimulatedWorld simulated = *fx6::readSimulatedWorld("sim:" + samples + "/drives/campus_default/world.yaml");
  return simulated;
}

PipelineConfig
config()
{
  return io::loadPipelineConfig(samples + "/config/fx6_dataset2.yaml");
}

TerrainClassifier
classifier(bool camera)
{
  return io::readTerrainClassifier({samples + "/models/campus_lidar.forest",
                                    camera ? samples + "/models/campus_lbp.forest" : std::string(), true});
}

/** 64 frames of the simulated FX6 as the grabber delivers them (as fast as they are read), annotated. */
const std::vector<LiveFrame>&
frames()
{
  static const std::vector<LiveFrame> recorded = [] {
    fx6::SourceOptions options;
    options.realtime = false;
    const fx6::SimulatedWorld simulated = world();
    Fx6Grabber grabber(fx6::makeTransport(simulated, options));
    const LiveFrameAnnotator annotate = simulatedWorldAnnotator(simulated);
    std::mutex mutex;
    std::vector<LiveFrame> out;
    std::function<Fx6Grabber::sig_cb_fx6_point_cloud> on_cloud = [&](const pcl::PointCloud<pcl::PointXYZI>::ConstPtr& cloud) {
      std::lock_guard<std::mutex> lock(mutex);
      if (out.size() < 64)
        out.push_back(annotate(cloud));
    };
    grabber.registerCallback(on_cloud);
    grabber.start();
    for (int wait = 0; wait < 600; ++wait) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (out.size() >= 64)
          break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    grabber.stop();
    if (out.size() < 64)
      fail("the simulated FX6 delivered " + std::to_string(out.size()) + " of 64 frames");
    return out;
  }();
  return recorded;
}

/** image_every 0: LiDAR only. */
void
BM_LiveWorker(benchmark::State& state)
{
  const auto image_every = static_cast<unsigned>(state.range(0));
  SpatioTemporalPipeline pipeline(config(), classifier(image_every > 0));
  const LiveImageSource images = image_every > 0 ? simulatedCameraImages(world(), simulatedCamera(), image_every) : nullptr;
  const CameraModel camera = simulatedCamera();
  std::size_t next = 0, with_image = 0;
  for (auto _ : state) {
    LiveFrame frame = frames()[next];
    next = (next + 1) % frames().size();
    if (images)
      frame.image = images(frame);
    with_image += frame.image.empty() ? 0 : 1;
    benchmark::DoNotOptimize(pipeline.process(frame.cloud, frame.map_T_sensor, frame.stamp_s, frame.image, camera));
  }
  if (image_every > 0 && with_image == 0)
    fail("no frame had an image");
  state.SetItemsProcessed(state.iterations());
  state.counters["images"] = static_cast<double>(with_image);
}
BENCHMARK(BM_LiveWorker)->ArgName("image_every")->Arg(0)->Arg(8)->Arg(1)->Unit(benchmark::kMillisecond);

void
BM_LiveSession16Hz(benchmark::State& state)
{
  const double duration_s = 6.0;
  LiveReport report;
  for (auto _ : state) {
    const fx6::SimulatedWorld simulated = world();
    SpatioTemporalPipeline pipeline(config(), classifier(true));
    LiveSessionParameters parameters;
    parameters.view_every = 8;
    parameters.camera = simulatedCamera();
    parameters.robot_T_lidar = simulated.robot_T_lidar;
    parameters.annotate = simulatedWorldAnnotator(simulated);
    parameters.images = simulatedCameraImages(simulated, parameters.camera, 8);
    std::shared_ptr<SceneRenderer> renderer; // made on the view thread, as VTK wants
    LiveSession::ViewCallback view = [renderer](const LiveView& v) mutable {
      if (!renderer)
        renderer = std::make_shared<SceneRenderer>();
      benchmark::DoNotOptimize(renderer->render(
          scene::classifiedFrame(v.result, *v.input.cloud, v.input.map_T_sensor, *v.map, v.input.image, 0.15f),
          Viewpoint::follow));
    };
    Fx6Grabber grabber(fx6::makeTransport(simulated));
    LiveSession session(grabber, pipeline, parameters, view);
    session.start();
    std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
    session.stop();
    report = session.report();
  }
  const LiveStatus& s = report.status;
  if (s.processed == 0 || s.views_rendered == 0)
    fail("the session processed " + std::to_string(s.processed) + " frames and rendered " + std::to_string(s.views_rendered) + " views");
  state.counters["received"] = static_cast<double>(s.received);
  state.counters["processed"] = static_cast<double>(s.processed);
  state.counters["dropped"] = static_cast<double>(s.dropped);
  state.counters["input_hz"] = s.input_rate_hz;
  state.counters["views"] = static_cast<double>(s.views_rendered);
  state.counters["views_skipped"] = static_cast<double>(s.views_skipped);
  state.counters["cpu_share"] = report.cpu_seconds / s.elapsed_s;
}
BENCHMARK(BM_LiveSession16Hz)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
