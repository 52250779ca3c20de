// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain live`: the FX6 grabber through the spatio-temporal pipeline in real time (LiveSession).

#include "command.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grabber/fx6_grabber.h>
#include <pcl_terrain/grabber/live_session.h>
#include <pcl_terrain/grabber/source.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/localization_run.h>
#include <pcl_terrain/visualization/grid_image.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct LiveOptions {
  std::string source;
  unsigned rate_hz{16};
  std::string config_file;
  io::TerrainClassifierFiles model;
  std::string object_model;
  std::string localize_on;
  std::string map_out;
  std::string view_dir;
  unsigned view_every{8};
  unsigned image_every{8};
  std::string viewpoint{"follow"};
  double duration_s{0.0};
  std::string report_file;
  std::size_t queue{8};
};

volatile std::sig_atomic_t stop_signal = 0;

void
onStopSignal(int signal)
{
  stop_signal = signal;
}

/** SIGINT and SIGTERM end the run in order (map and report written) instead of killing it. */
void
installStopHandlers()
{
  struct sigaction action {};
  action.sa_handler = &onStopSignal;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

std::unique_ptr<Fx6Grabber>
openGrabber(const LiveOptions& options, const std::optional<fx6::SimulatedWorld>& world)
{
  if (options.source.rfind("replay:", 0) == 0)
    return std::make_unique<Fx6ReplayGrabber>(options.source.substr(7), true);
  fx6::SourceOptions source;
  source.rate_hz = options.rate_hz;
  Fx6Grabber::Parameters parameters;
  parameters.rate_hz = options.rate_hz;
  return std::make_unique<Fx6Grabber>(world ? fx6::makeTransport(*world, source) : fx6::makeTransport(options.source, source),
                                      parameters);
}

std::string
statusLine(const LiveStatus& s, std::size_t capacity)
{
  std::ostringstream line;
  const SpatioTemporalTimes& t = s.last_times;
  line << std::fixed << std::setprecision(1) << "live " << s.elapsed_s << " s: in " << s.received << " ("
       << s.input_rate_hz << " Hz), out " << s.processed << " (" << s.output_rate_hz << " Hz), dropped " << s.dropped
       << ", failed " << s.failed << ", corrupt " << s.sensor.messages_corrupt << ", queue " << s.queued << "/"
       << capacity << ", views " << s.views_rendered << ", objects " << s.objects << ", localized " << s.localized
       << ", rss " << s.rss_kb / 1024 << " MB" << std::setprecision(2) << " | ms: lidar " << t.lidar.total()
       << " forest " << t.forest_ms << " camera " << t.camera_ms << " crf " << t.crf_ms << " map " << t.map_ms
       << " elevation " << t.elevation_ms << " objects " << t.objects_ms;
  return line.str();
}

/** Renders every view it is handed into DIR/live_NNNNNN.png; lives on the session's view thread. */
class LiveViewWriter {
public:
  LiveViewWriter(const LiveOptions& options, float obstacle_height)
  : options_(options), obstacle_height_(obstacle_height), viewpoint_(viewpointFromName(options.viewpoint))
  {}

  void
  operator()(const LiveView& view)
  {
    // VTK wants the thread that renders to be the one that created the window: created here.
    if (!renderer_)
      renderer_ = std::make_shared<SceneRenderer>();
    Scene scene = scene::classifiedFrame(view.result, *view.input.cloud, view.input.map_T_sensor, *view.map,
                                         view.input.image, obstacle_height_);
    if (view.result.objects)
      scene.boxes = scene::boxesFromObjects(*view.result.objects, view.result.map_T_ground,
                                            view.map->parameters().object_class_names);
    std::ostringstream title;
    // The source's last component: a world file's path would crowd the rates out of the line.
    title << std::fixed << std::setprecision(1) << fs::path(options_.source).filename().string() << "  frame " << view.input.sequence << "  in "
          << view.status.input_rate_hz << " Hz, out " << view.status.output_rate_hz << " Hz, dropped "
          << view.status.dropped << "  |  pipeline " << std::setprecision(2) << view.result.times.total() << " ms";
    if (view.localization) {
      // The prior map, the live map and the world share one frame here (readSimulatedWorld()).
      for (const Particle& particle : view.particles)
        scene.localization.particles.push_back(particle.pose());
      scene.localization.estimate = view.localization->result.pose;
      scene.localization.truth = view.localization->true_pose;
      const auto legend = scene::localizationLegend(scene.localization);
      scene.legend.insert(scene.legend.end(), legend.begin(), legend.end());
      title << "  |  MCL error " << view.localization->error_m << " m";
    }
    scene.title = title.str();
    std::ostringstream name;
    name << "live_" << std::setw(6) << std::setfill('0') << view.input.sequence << ".png";
    grid_image::writePng((fs::path(options_.view_dir) / name.str()).string(), renderer_->render(scene, viewpoint_));
  }

private:
  const LiveOptions& options_;
  float obstacle_height_;
  Viewpoint viewpoint_;
  std::shared_ptr<SceneRenderer> renderer_; // shared: std::function copies the writer
};

/** The localization part of the report: the estimate and its error per frame, and their summary. */
nlohmann::json
localizationJson(const LiveOptions& options, const LiveReport& report, const LocalizationRun& run)
{
  nlohmann::json frames = nlohmann::json::array();
  for (const LocalizationFrameRecord& record : run.records())
    frames.push_back({{"frame", record.frame},
                      {"estimate", {record.estimate_in_world.x(), record.estimate_in_world.y(), record.estimate_in_world.z()}},
                      {"error_m", record.error_m},
                      {"odometry_error_m", record.odometry_error_m},
                      {"effective_sample_size", record.result.effective_sample_size}});
  const LocalizationSummary summary = run.summary();
  const auto errors = [](const LocalizationScore& score) {
    return nlohmann::json{{"mean", score.mean_position_error_m},
                          {"max", score.max_position_error_m},
                          {"final", score.final_position_error_m}};
  };
  return {{"map", options.localize_on},
          {"localized", report.status.localized},
          {"failed", report.status.localization_failed},
          {"last_failure", report.last_localization_failure},
          {"distance_m", summary.distance_m},
          {"error_m", errors(summary.filter)},
          {"odometry_error_m", errors(summary.odometry)},
          {"mean_frame_ms", summary.mean_frame_ms},
          {"mean_filter_ms", summary.mean_filter_ms},
          {"frames", frames}};
}

nlohmann::json
reportJson(const LiveOptions& options,
           const LiveReport& report,
           const SpatioTemporalPipeline& pipeline,
           const std::optional<LocalizationRun>& localization)
{
  const LiveStatus& s = report.status;
  nlohmann::json stages;
  for (const auto& [name, summary] : report.stages)
    stages[name] = {{"median", summary.median_ms}, {"p99", summary.p99_ms}, {"mean", summary.mean_ms}};
  nlohmann::json report_json{
      {"command", "live"},
      {"source", options.source},
      {"rate_hz", options.rate_hz},
      {"model", options.model.model},
      {"camera_model", options.model.camera_model},
      {"spatial", options.model.spatial},
      {"duration_s", s.elapsed_s},
      {"frames",
       {{"received", s.received},
        {"processed", s.processed},
        {"dropped", s.dropped},
        {"failed", s.failed},
        {"corrupt", s.sensor.messages_corrupt},
        {"sensor_dropped", s.sensor.frames_dropped}}},
      {"rates_hz", {{"input", s.input_rate_hz}, {"output", s.output_rate_hz}, {"sensor", s.sensor.meanRateHz()}}},
      {"stage_ms", stages},
      {"cpu_seconds", report.cpu_seconds},
      {"cpu_share", s.elapsed_s > 0.0 ? report.cpu_seconds / s.elapsed_s : 0.0},
      {"memory_kb", {{"rss_start", report.rss_start_kb}, {"rss_end", report.rss_end_kb}, {"rss_peak", report.rss_peak_kb}}},
      {"views", {{"rendered", s.views_rendered}, {"skipped", s.views_skipped}, {"failed", s.views_failed}}},
      {"stream_error", report.stream_error},
      {"last_failure", report.last_failure},
      {"last_view_error", report.last_view_error}};
  if (pipeline.hasMap())
    report_json["map"] = {{"directory", options.map_out},
                   {"size", {pipeline.map().size().x(), pipeline.map().size().y()}}};
  if (!options.object_model.empty()) {
    nlohmann::json by_class = nlohmann::json::object();
    const std::vector<std::string> names = pipeline.mapParameters().object_class_names;
    for (std::size_t c = 0; c < names.size(); ++c)
      by_class[names[c]] = c < report.objects_by_class.size() ? report.objects_by_class[c] : 0;
    report_json["objects"] = {{"model", options.object_model}, {"found", s.objects}, {"by_class", by_class}};
  }
  if (localization)
    report_json["localization"] = localizationJson(options, report, *localization);
  return report_json;
}

/** Monte Carlo localization on the prior map in `map_dir`, started around the robot's first true
 * pose; the map's frame is the world's (a map of `live` or `map` on a drive of the same world). */
LocalizationRun
openLocalization(const std::string& map_dir, const PipelineConfig& config, const TerrainClassifier& classifier)
{
  const TerrainMap map = io::loadTerrainMap(map_dir, classifier.lidarForest().schema().class_names);
  LocalizationRunParameters parameters;
  // As `localize` tracks (docs/localization.md): no random particles for a belief that starts at the truth.
  parameters.filter.alpha_slow = 0.0;
  return LocalizationRun(config, classifier, map, std::nullopt, parameters);
}

void
runLive(const LiveOptions& options)
{
  installStopHandlers(); // from here on Ctrl-C ends the run in order, also while the models load
  const auto world = fx6::readSimulatedWorld(options.source);
  const auto require_camera = [&](bool needed) {
    if (needed && !world)
      PCL_TERRAIN_THROW(InvalidParameter, "--camera-model (or a model whose CRF uses colours) needs camera images; source '"
                                              << options.source << "' has none (only sim:WORLD.yaml simulates a camera here)");
  };
  require_camera(!options.model.camera_model.empty()); // before the models are read
  if (!options.localize_on.empty() && !(world && world->robot))
    PCL_TERRAIN_THROW(InvalidParameter, "--localize-on needs odometry and the robot's start pose; source '"
                                            << options.source << "' has none (only sim:WORLD.yaml with a trajectory drives a robot here)");
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  SpatioTemporalPipeline pipeline(config, io::readTerrainClassifier(options.model), io::readObjectClassifier(options.object_model));
  const bool camera = pipeline.classifier().usesImage();
  require_camera(camera);
  std::optional<LocalizationRun> localization;
  if (!options.localize_on.empty())
    localization.emplace(openLocalization(options.localize_on, config, pipeline.classifier()));
  if (!options.view_dir.empty())
    fs::create_directories(options.view_dir);

  LiveSessionParameters parameters;
  parameters.queue_capacity = options.queue;
  parameters.view_every = options.view_dir.empty() ? 0 : options.view_every;
  if (world) {
    parameters.robot_T_lidar = world->robot_T_lidar;
    parameters.camera = simulatedCamera();
    parameters.annotate = simulatedWorldAnnotator(*world);
    if (camera)
      parameters.images = simulatedCameraImages(*world, parameters.camera, options.image_every);
  }
  LiveSession::ViewCallback view;
  if (parameters.view_every > 0)
    view = LiveViewWriter(options, config.elevation.obstacle_height);
  const std::unique_ptr<Fx6Grabber> grabber = openGrabber(options, world);
  LiveSession session(*grabber, pipeline, parameters, view, localization ? &*localization : nullptr);

  if (stop_signal == 0)
    session.start();
  std::cout << "live: " << grabber->transport().describe() << " at " << options.rate_hz << " Hz"
            << (camera ? " with the simulated camera" : "") << "; Ctrl-C stops" << std::endl;
  const auto start = std::chrono::steady_clock::now();
  auto next_status = start + std::chrono::seconds(1);
  while (session.streaming() && stop_signal == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_status) {
      std::cout << statusLine(session.status(), options.queue) << std::endl;
      next_status += std::chrono::seconds(1);
    }
    if (options.duration_s > 0.0 && std::chrono::duration<double>(now - start).count() >= options.duration_s)
      break;
  }
  session.stop();
  const LiveReport report = session.report();
  std::cout << statusLine(report.status, options.queue) << std::endl;
  if (stop_signal != 0)
    std::cout << "live: stopped by signal " << stop_signal << "; the queue was processed" << std::endl;

  // The map first: it is what a run exists for. Both outputs are attempted even if one fails.
  std::exception_ptr first_error;
  if (!options.map_out.empty() && pipeline.hasMap()) {
    try {
      TerrainMap& map = pipeline.map();
      map.shrinkToFit();
      io::MapSaveOptions save;
      save.obstacle_height = config.elevation.obstacle_height;
      save.config_yaml = io::pipelineConfigToYaml(config);
      io::writeDirectoryAtomically(options.map_out, [&](const std::string& directory) {
        io::saveTerrainMap(map, directory, save);
      });
      std::cout << "live: map (" << map.size().x() << " x " << map.size().y() << " cells) in " << options.map_out << std::endl;
    }
    catch (const Error&) {
      first_error = std::current_exception();
    }
  }
  if (!options.report_file.empty()) {
    try {
      io::writeTextAtomically(options.report_file, reportJson(options, report, pipeline, localization).dump(2) + "\n");
      std::cout << "live: report in " << options.report_file << std::endl;
    }
    catch (const Error&) {
      if (!first_error)
        first_error = std::current_exception();
    }
  }
  if (first_error)
    std::rethrow_exception(first_error);
  if (!report.stream_error.empty())
    PCL_TERRAIN_THROW(DeviceError, "the stream ended: " << report.stream_error << " (after " << report.status.received
                                       << " frames; the map and the report so far were written)");
}

void
setupLive(CLI::App& app)
{
  auto options = std::make_shared<LiveOptions>();
  CLI::App* live = app.add_subcommand("live", "The FX6 through the spatio-temporal pipeline in real time: map, views, report");
  live->add_option("--source", options->source, "sim[:flat|boxes|campus|WORLD.yaml], serial:DEVICE, usb:VID:PID or replay:DIR")
      ->required();
  live->add_option("--rate", options->rate_hz, "Frame rate to request, Hz")->check(CLI::IsMember({8, 16}))->capture_default_str();
  live->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML, docs/parameters.md)");
  live->add_option("-m,--model", options->model.model, "Model of `pcl_terrain train -f lidar` (with --spatial for the CRF)")
      ->required()
      ->check(CLI::ExistingFile);
  live->add_option("--camera-model", options->model.camera_model, "Camera forest on the same classes (needs a camera: sim:WORLD.yaml)")
      ->check(CLI::ExistingFile);
  live->add_flag("--spatial", options->model.spatial, "CRF and Eq. 6.7 before the map update (spatio-temporal)");
  live->add_option("--object-model", options->object_model,
                   "Object model (train --objects): the frames' objects in the map's object layer and the views (§6.6)")
      ->check(CLI::ExistingFile);
  live->add_option("--localize-on", options->localize_on,
                   "Map directory on the model's classes: Monte Carlo localization on it while driving (§6.5; needs sim:WORLD.yaml)")
      ->check(CLI::ExistingDirectory);
  live->add_option("--image-every", options->image_every,
                   "The simulated camera's rate: an image every N-th frame (8: 2 Hz at 16 Hz, as the drives of data set II)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  live->add_option("--map-out", options->map_out, "Map directory written atomically at the end (docs/formats.md)");
  live->add_option("--view", options->view_dir, "Folder for rendered views (live_NNNNNN.png), off-screen");
  live->add_option("--view-every", options->view_every, "Render every N-th processed frame")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  live->add_option("--viewpoint", options->viewpoint, "Views from behind the robot (follow), above (top) or the LiDAR (sensor)")
      ->check(CLI::IsMember({"follow", "top", "sensor"}))
      ->capture_default_str();
  live->add_option("--duration", options->duration_s, "Stop after S seconds (0: until Ctrl-C or the end of the stream)")
      ->check(CLI::NonNegativeNumber);
  live->add_option("--report", options->report_file, "JSON report: frames received/processed/dropped/corrupt, rates, stage times, memory");
  live->add_option("--queue", options->queue, "Frames the queue holds before the oldest is dropped")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  live->footer(R"(The grabber's frames go through a bounded queue to one pipeline worker; when it falls
behind the oldest frames are dropped and counted (received = processed + failed + dropped).
A status line is printed once a second. SIGINT/SIGTERM stop the grabber, finish the queue and
write the map and the report; a lost device ends the run with an error after writing them.
sim:WORLD.yaml drives the world's trajectory (true poses, the simulated camera); other sources
map in the sensor's own frame (no odometry input yet).

Examples:
  pcl_terrain live --source sim:samples/worlds/campus_loop.yaml -m campus.forest --spatial --duration 10 --map-out out/live_map --report out/live.json
  pcl_terrain live --source serial:/dev/ttyUSB0 -m campus.forest --view out/views --view-every 8)");
  live->callback([options] { runLive(*options); });
}

const bool live_registered = registerCommand("live", &setupLive);

} // namespace
} // namespace pcl_terrain::apps
