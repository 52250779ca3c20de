// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain localize`: a drive localized on the map of another (§6.5, §6.7).

#include "command.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/localization_frames.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/io/terrain_raster_map.h>
#include <pcl_terrain/pipeline/localization_run.h>
#include <pcl_terrain/visualization/grid_image.h>
#include <pcl_terrain/visualization/localization_image.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct LocalizeOptions {
  std::string map_dir;
  std::vector<std::string> inputs;
  std::string model_file;
  std::string camera_model_file;
  std::string object_model_file;
  double object_share{ParticleWeightingParameters().object_share};
  bool spatial{false};
  std::string config_file;
  std::string map_drive;
  int particles{MonteCarloLocalizationParameters().particles};
  double kappa{ParticleWeightingParameters().kappa};
  // amcl's default (recovery_alpha_slow = 0): on the campus loop the filter's default injection
  // replaced up to 60 % of a tracking belief where the map explains the frames less well (seen:
  // jumps of 40 m), so random particles are for --global and --kidnap-at runs that ask for them.
  double alpha_slow{0.0};
  double alpha_fast{MonteCarloLocalizationParameters().alpha_fast};
  std::vector<double> init;
  bool global{false};
  int kidnap_at{-1};
  std::uint32_t seed{MonteCarloLocalizationParameters().seed};
  int png_every{0};
  double segment_tolerance_m{LocalizationRunParameters().segment_tolerance_m};
  std::string output_dir;
  std::string report_file;
};

/** The drive the map was built from: --map-drive, else the one entry of `inputs` in the map's
 * report.json when that is a drive directory; empty if unknown (or several inputs). */
std::string
mappingDrive(const LocalizeOptions& options)
{
  if (!options.map_drive.empty())
    return options.map_drive;
  const fs::path report = fs::path(options.map_dir) / "report.json";
  if (!fs::is_regular_file(report))
    return "";
  std::ifstream in(report);
  const nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
  if (json.is_discarded() || !json.contains("inputs") || !json["inputs"].is_array() || json["inputs"].size() != 1 ||
      !json["inputs"][0].is_string())
    return "";
  const std::string input = json["inputs"][0];
  return io::isDriveDirectory(input) ? input : "";
}

nlohmann::json
driftJson(const io::DriveInfo& info)
{
  const io::OdometryDrift drift = io::odometryDrift(info);
  return {{"drive", info.directory}, {"mean_m", drift.mean_m}, {"max_m", drift.max_m}, {"final_m", drift.final_m}};
}

nlohmann::json
optionalNumber(const std::optional<double>& value)
{
  return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json
scoreJson(const LocalizationScore& score)
{
  return {{"success", score.success},
          {"segment_accuracy", score.segment_accuracy},
          {"mean_position_error_m", score.mean_position_error_m},
          {"final_position_error_m", score.final_position_error_m},
          {"max_position_error_m", score.max_position_error_m},
          {"converged_after_m", optionalNumber(score.converged_after_m)},
          {"recovered_after_m", optionalNumber(score.recovered_after_m)}};
}

/** The true pose in the map frame, for drawing. */
std::optional<Pose2d>
trueInMap(const LocalizationFrameRecord& record, const Eigen::Isometry2d& map_T_world)
{
  if (!record.true_pose)
    return std::nullopt;
  return poseOfIsometry(map_T_world * isometryOfPose(*record.true_pose));
}

void
runLocalize(const LocalizeOptions& options)
{
  if (options.inputs.size() != 1 || !io::isDriveDirectory(options.inputs[0]))
    PCL_TERRAIN_THROW(InvalidInput, "localize: expected one drive directory (with drive.yaml, which carries the odometry); got "
                                        << options.inputs.size() << " input(s), first '" << options.inputs[0] << "'");
  const TerrainClassifier classifier =
      io::readTerrainClassifier({options.model_file, options.camera_model_file, options.spatial});
  const std::vector<std::string>& classes = classifier.lidarForest().schema().class_names;
  const TerrainMap map = io::loadTerrainMap(options.map_dir, classes);
  const PipelineConfig config = !options.config_file.empty()
                                    ? io::loadPipelineConfig(options.config_file)
                                    : io::readMapPipelineConfig(options.map_dir).value_or(PipelineConfig());

  const std::string& drive = options.inputs[0];
  const io::DriveInfo info = io::readDriveInfo(drive);
  const std::size_t frames = info.frames.size();
  if (options.kidnap_at >= 0 && static_cast<std::size_t>(options.kidnap_at) >= frames)
    PCL_TERRAIN_THROW(InvalidParameter, "--kidnap-at " << options.kidnap_at << ": the drive " << drive << " has " << frames
                                                       << " frames; expected a frame in [0, " << frames << ")");
  LocalizationRunParameters parameters;
  parameters.filter.particles = options.particles;
  parameters.filter.weighting.kappa = options.kappa;
  parameters.filter.weighting.object_share = options.object_share;
  parameters.filter.alpha_slow = options.alpha_slow;
  parameters.filter.alpha_fast = options.alpha_fast;
  parameters.filter.seed = options.seed;
  parameters.global = options.global;
  if (!options.init.empty())
    parameters.initial_pose = Pose2d(options.init[0], options.init[1], options.init[2]);
  parameters.kidnap_at = options.kidnap_at;
  parameters.segment_tolerance_m = options.segment_tolerance_m;
  nlohmann::json drift; // of the mapping drive, when known
  const std::string map_drive = mappingDrive(options);
  if (!map_drive.empty()) {
    const io::DriveInfo map_info = io::readDriveInfo(map_drive);
    if (!map_info.frames.empty())
      parameters.map_T_world = localizationMapInWorld(map_info.frames.front().odometry, planarPose(map_info.frames.front().world_T_robot));
    drift = driftJson(map_info);
  }
  if (!info.frames.empty())
    parameters.world_T_odometry =
        localizationMapInWorld(info.frames.front().odometry, planarPose(info.frames.front().world_T_robot)).inverse();

  const io::TerrainRaster raster = io::readTerrainRaster((fs::path(drive) / "terrain_map.yaml").string());
  LocalizationRun run(config, classifier, map, io::terrainMapOfRaster(raster, classes, map.resolution()), parameters,
                      io::readObjectClassifier(options.object_model_file));

  fs::create_directories(options.output_dir);
  const fs::path out(options.output_dir);
  std::ostringstream csv;
  csv << std::setprecision(9) << io::localizationCsvHeader();
  const std::size_t moments[] = {0, frames / 3, 2 * frames / 3, frames - 1}; // the four panels of Fig. 6.6c
  std::vector<cv::Mat> moment_panels;
  const auto report_frame = [&](const io::LocalizationProgress& progress) {
    const std::size_t i = progress.index;
    std::cerr << "frame " << i + 1 << "/" << frames << ": ";
    if (progress.record == nullptr) {
      std::cerr << "skipped: " << progress.error << "\n";
      return;
    }
    const LocalizationFrameRecord& record = *progress.record;
    io::writeLocalizationCsvRow(csv, record, progress.stamp_s);
    std::cerr << "estimate (" << std::fixed << std::setprecision(2) << record.estimate_in_world.x() << ", "
              << record.estimate_in_world.y() << ") error " << record.error_m << " m (odometry " << record.odometry_error_m
              << " m), " << record.result.particles << " particles"
              << (record.true_segment >= 0 ? (record.in_true_segment ? ", in the true segment" : ", OUTSIDE the true segment") : "")
              << "\n";
    const bool moment = std::find(std::begin(moments), std::end(moments), i) != std::end(moments);
    const bool every = options.png_every > 0 && i % static_cast<std::size_t>(options.png_every) == 0;
    if (!moment && !every)
      return;
    std::ostringstream title;
    title << std::fixed << "frame " << i << ", " << std::setprecision(1) << record.distance_m << " m driven, error "
          << std::setprecision(2) << record.error_m << " m";
    const cv::Mat image = localization_image::particles(map, run.filter().particles(), record.result.pose,
                                                        trueInMap(record, parameters.map_T_world), title.str(),
                                                        config.elevation.obstacle_height);
    if (every) {
      std::ostringstream name;
      name << "particles_" << std::setw(6) << std::setfill('0') << i << ".png";
      grid_image::writePng((out / name.str()).string(), image);
    }
    if (moment && moment_panels.size() < 4)
      moment_panels.push_back(image);
  };
  const std::vector<std::string> failures =
      io::localizeFrames(io::openFrameSource({drive}, {{}, classifier.usesImage(), false}), run, report_frame);
  if (run.records().empty())
    PCL_TERRAIN_THROW(InvalidInput, drive << ": no frame could be localized (" << failures.size() << " of " << frames << " failed)");
  io::writeTextAtomically((out / "frames.csv").string(), csv.str());
  if (!moment_panels.empty())
    grid_image::writePng((out / "particles_moments.png").string(), grid_image::composePanels(moment_panels));
  grid_image::writePng((out / "error.png").string(),
                       localization_image::errorOverDistance(run.records(), "position error over distance driven: " + drive));

  const LocalizationSummary summary = run.summary();
  nlohmann::json report{{"command", "localize"},
                        {"map", options.map_dir},
                        {"input", drive},
                        {"model", options.model_file},
                        {"spatial", options.spatial},
                        {"particles", options.particles},
                        {"kappa", options.kappa},
                        {"object_model", options.object_model_file.empty() ? nlohmann::json() : nlohmann::json(options.object_model_file)},
                        {"object_share", options.object_model_file.empty() ? 0.0 : options.object_share},
                        {"objects", summary.objects},
                        {"object_cells", summary.object_cells},
                        {"frames_with_object_cells", summary.frames_with_object_cells},
                        {"alpha_slow", options.alpha_slow},
                        {"alpha_fast", options.alpha_fast},
                        {"seed", options.seed},
                        {"start", options.global ? "global" : options.init.empty() ? "true_pose" : "init"},
                        {"kidnap_at", options.kidnap_at >= 0 ? nlohmann::json(options.kidnap_at) : nlohmann::json()},
                        {"segment_tolerance_m", options.segment_tolerance_m},
                        {"frames", frames},
                        {"failed", failures.size()},
                        {"failures", failures},
                        {"scored_frames", summary.scored_frames},
                        {"distance_m", summary.distance_m},
                        {"mean_frame_ms", summary.mean_frame_ms},
                        {"mean_filter_ms", summary.mean_filter_ms},
                        {"odometry", scoreJson(summary.odometry)},
                        {"map_drive_odometry_drift", drift}};
  report.update(scoreJson(summary.filter));
  const std::string report_path = options.report_file.empty() ? (out / "report.json").string() : options.report_file;
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Localized " << run.records().size() << " of " << frames << " frames of " << drive << " on " << options.map_dir
            << ": " << (summary.filter.success ? "success" : "no success") << " (§6.7), in the true segment "
            << std::setprecision(1) << std::fixed << 100.0 * summary.filter.segment_accuracy << " % (odometry alone "
            << 100.0 * summary.odometry.segment_accuracy << " %), mean error " << std::setprecision(2)
            << summary.filter.mean_position_error_m << " m (odometry alone " << summary.odometry.mean_position_error_m
            << " m); report: " << report_path << "\n";
}

void
setupLocalize(CLI::App& app)
{
  auto options = std::make_shared<LocalizeOptions>();
  CLI::App* cmd = app.add_subcommand("localize", "A drive localized on a terrain map by Monte Carlo localization (§6.5, §6.7)");
  cmd->add_option("inputs", options->inputs, "A drive directory (with odometry and, for scoring, true poses)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--map", options->map_dir, "Map directory of `pcl_terrain map`")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-m,--model", options->model_file, "Model of `pcl_terrain train -f lidar` on the map's classes")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--camera-model", options->camera_model_file, "Camera model on the same classes")->check(CLI::ExistingFile);
  cmd->add_option("--object-model", options->object_model_file,
                  "Object model (train --objects) of the map's object layer: the frames' objects enter the weight (w_o, §6.6)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--object-share", options->object_share,
                  "λ of w = (1 − λ)(κ w_t + (1 − κ) w_h) + λ w_o with --object-model")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--spatial", options->spatial, "CRF and Eq. 6.7 on each frame's grid before the observation");
  cmd->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML; default: the config stored in the map)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--map-drive", options->map_drive,
                  "The drive the map was built from, for the map frame in the world and its odometry drift "
                  "(default: the input named by MAP/report.json)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--particles", options->particles, "Number of particles N")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--kappa", options->kappa, "κ of w = κ w_t + (1 − κ) w_h (§6.5.1)")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--alpha-slow", options->alpha_slow,
                  "Augmented MCL: decay of the long-term likelihood average; 0 (default, as amcl): no random "
                  "particles; 0.001 for --global and --kidnap-at (docs/localization.md)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--alpha-fast", options->alpha_fast, "Augmented MCL: decay of the short-term likelihood average")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  auto* init = cmd->add_option("--init", options->init, "Initial pose X,Y,YAW in the map frame (m, m, rad; default: the true start)")
                   ->delimiter(',')
                   ->expected(3);
  cmd->add_flag("--global", options->global, "Global localization: particles over the whole map")->excludes(init);
  cmd->add_option("--kidnap-at", options->kidnap_at,
                  "At this frame carry the belief 20 m back along the estimated track (kidnapped robot)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", options->seed, "Seed of the particle filter")->capture_default_str();
  cmd->add_option("--png-every", options->png_every, "Write the particles over the map every N frames (0: never)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--segment-tolerance", options->segment_tolerance_m,
                  "An estimate this close to the true terrain segment counts as in it, metres")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("-o,--output", options->output_dir, "Output directory: frames.csv, error.png, particles PNGs")->required();
  cmd->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  cmd->footer(R"(Per frame: the spatio-temporal pipeline's classification steps, the observation of the
labelled and occupied cells, the motion update from the odometry increment, the sensor update
(Eq. 6.8-6.10) and the estimate. Scored against the drive's true poses and the segments of its
true terrain raster; the report holds success (§6.7), segment_accuracy, the position errors,
converged_after_m (--global), recovered_after_m (--kidnap-at) and the same for odometry alone.
See docs/localization.md.

Examples:
  pcl_terrain localize out/drive2 --map out/map1 -m campus_crf.forest --spatial -o out/loc --report out/loc.json
  pcl_terrain localize out/drive2 --map out/map1 -m campus_crf.forest --spatial --global -o out/loc_global)");
  cmd->callback([options] { runLocalize(*options); });
}

const bool localize_registered = registerCommand("localize", &setupLocalize);

} // namespace
} // namespace pcl_terrain::apps
