// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain map`: drives or SemanticKITTI-style sequences → the spatio-temporal terrain +
// elevation map of §6.3–6.4, scored against the truth the inputs carry.

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/map_io.h>
#include <pcl_terrain/io/mapping_run.h>
#include <pcl_terrain/io/pipeline_config_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct MapOptions {
  std::vector<std::string> inputs;
  std::string model_file;
  std::string camera_model_file;
  std::string object_model_file;
  bool spatial{false};
  bool true_poses{false};
  bool compare{false};
  std::size_t png_every{0};
  std::string labels;
  std::vector<double> region; ///< X0, Y0, X1, Y1 (map frame, metres); empty: none
  std::string config_file;
  std::string output_dir;
  std::string report_file;
};

/** A rate for JSON: null where nothing was scored. */
nlohmann::json
rate(double value)
{
  return std::isnan(value) ? nlohmann::json() : nlohmann::json(value);
}

nlohmann::json
scoreJson(const io::MapScore& score)
{
  nlohmann::json json{{"truth", score.truth.empty() ? nlohmann::json() : nlohmann::json(score.truth)},
                      {"classification_rate", rate(score.terrain.classificationRate())},
                      {"scored_cells", static_cast<long long>(score.terrain.counts().sum())}};
  if (score.elevation) {
    const ElevationScore& e = *score.elevation;
    json.update({{"elevation_rmse_m", rate(e.rmse_m)},
                 {"obstacle_precision", rate(e.obstacle_precision)},
                 {"obstacle_recall", rate(e.obstacle_recall)},
                 {"elevation_cells", e.height_cells},
                 {"true_obstacle_cells", e.true_obstacles},
                 {"mapped_obstacle_cells", e.mapped_obstacles}});
  }
  return json;
}

nlohmann::json
methodsJson(const MethodConfusions& methods, const std::vector<std::string>& class_names)
{
  nlohmann::json json{{"cellwise", rate(methods.cellwise.classificationRate())},
                      {"spatial", rate(methods.spatial.classificationRate())},
                      {"temporal", rate(methods.temporal.classificationRate())},
                      {"spatio_temporal", rate(methods.spatio_temporal.classificationRate())},
                      {"scored_frames", methods.frames},
                      {"scored_cells", static_cast<long long>(methods.cellwise.counts().sum())}};
  const Eigen::Matrix<double, 4, Eigen::Dynamic> rates = methods.perClassRates();
  for (std::size_t m = 0; m < MethodConfusions::method_names.size(); ++m)
    for (std::size_t k = 0; k < class_names.size(); ++k)
      json["per_class"][MethodConfusions::method_names[m]][class_names[k]] =
          rate(rates(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(k)));
  return json;
}

/** The --region window, checked before any frame is mapped. */
Eigen::AlignedBox2d
regionWindow(const std::vector<double>& region)
{
  const Eigen::AlignedBox2d window(Eigen::Vector2d(region[0], region[1]), Eigen::Vector2d(region[2], region[3]));
  if (!window.min().allFinite() || !window.max().allFinite() || (window.min().array() >= window.max().array()).any())
    PCL_TERRAIN_THROW(InvalidParameter, "--region " << region[0] << "," << region[1] << "," << region[2] << "," << region[3]
                                                    << ": expected X0,Y0,X1,Y1 in metres of the map frame with X0 < X1 and Y0 < Y1");
  return window;
}

/** A map cropped to the --region window: DIRECTORY/region.png at a scale where cells show
 * (Fig. 6.6d), and the window's classification rate, overall and per class. */
nlohmann::json
regionJson(const TerrainMap& map, const Eigen::AlignedBox2d& window, const std::string& directory,
           const std::vector<std::string>& inputs, const PointLabelTruth* point_truth, float obstacle_height)
{
  constexpr int pixels_per_cell = 8;
  TerrainMap cropped = map;
  cropped.crop(window);
  const std::string image = (fs::path(directory) / "region.png").string();
  io::writeMapImage(cropped, image, obstacle_height, pixels_per_cell);
  const io::MapScore score = io::scoreMap(cropped, inputs, point_truth, obstacle_height);
  nlohmann::json json{{"image", image},
                      {"size", {cropped.size().x(), cropped.size().y()}},
                      {"classification_rate", rate(score.terrain.classificationRate())},
                      {"scored_cells", static_cast<long long>(score.terrain.counts().sum())}};
  for (int k = 0; k < cropped.classCount(); ++k)
    json["per_class"][cropped.parameters().class_names[static_cast<std::size_t>(k)]] = rate(score.terrain.truePositiveRate(k));
  return json;
}

void
printProgress(const io::MappingProgress& progress, const TerrainMap* map)
{
  std::cout << "frame " << progress.index + 1 << "/" << progress.frames << ": ";
  if (progress.result == nullptr)
    std::cout << "skipped: " << progress.error << "\n";
  else
    std::cout << progress.result->observation.cells.size() << " map cells updated in " << std::fixed << std::setprecision(3)
              << progress.result->times.total() << " ms" << (progress.labelled ? ", scored" : "") << "; map "
              << map->size().x() << " x " << map->size().y() << " cells\n"
              << std::defaultfloat;
}

void
runMap(const MapOptions& options)
{
  const TerrainClassifier classifier =
      io::readTerrainClassifier({options.model_file, options.camera_model_file, options.spatial});
  if (options.compare && !classifier.hasSpatialModel())
    PCL_TERRAIN_THROW(InvalidParameter, "map --compare: the four methods of Tab. 6.1 need the CRF; expected --spatial "
                                        "with a model trained with --spatial");
  const std::optional<Eigen::AlignedBox2d> window =
      options.region.empty() ? std::nullopt : std::optional<Eigen::AlignedBox2d>(regionWindow(options.region));
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  io::FrameSourceOptions read;
  read.read.label_map = options.labels;
  read.load_images = classifier.usesImage();
  const FrameSource source = io::openFrameSource(options.inputs, read);
  const bool all_drives = std::all_of(options.inputs.begin(), options.inputs.end(), io::isDriveDirectory);
  MappingSession session(config, classifier, {options.compare, !all_drives}, io::readObjectClassifier(options.object_model_file));

  createOutputDirectory(options.output_dir);
  io::MappingRunOptions run;
  run.poses = options.true_poses ? io::MapPoses::true_pose : io::MapPoses::odometry;
  run.png_every = options.png_every;
  run.png_directory = (fs::path(options.output_dir) / "growth").string();
  if (run.png_every > 0)
    createOutputDirectory(run.png_directory);
  run.progress = [&](const io::MappingProgress& progress) {
    printProgress(progress, session.hasMap() ? &session.map() : nullptr);
  };
  const io::MappingRunSummary summary = io::mapFrames(source, session, run);
  if (!session.hasMap())
    PCL_TERRAIN_THROW(InvalidInput, options.inputs.front() << ": no frame could be mapped");

  io::MapSaveOptions save;
  save.obstacle_height = config.elevation.obstacle_height;
  save.config_yaml = io::pipelineConfigToYaml(config);
  TerrainMap& map = session.map();
  map.shrinkToFit();
  io::saveTerrainMap(map, options.output_dir, save);
  io::writeMapImage(map, (fs::path(options.output_dir) / "map.png").string(), save.obstacle_height, 2);
  const PointLabelTruth* point_truth = all_drives ? nullptr : &session.pointTruth();
  const auto perFrame = [&](double total_ms) { return summary.mapped > 0 ? total_ms / static_cast<double>(summary.mapped) : 0.0; };
  nlohmann::json report{{"command", "map"},
                        {"inputs", options.inputs},
                        {"model", options.model_file},
                        {"spatial", options.spatial},
                        {"poses", options.true_poses ? "true" : "odometry"},
                        {"projection", config.map.centre_point ? "centre_point" : "clipped_area"},
                        {"frames", summary.frames},
                        {"failed", summary.failures.size()},
                        {"failures", summary.failures},
                        {"labelled_frames", summary.labelled},
                        {"mean_frame_ms", perFrame(summary.total_ms)},
                        {"mean_map_ms", perFrame(summary.map_ms)},
                        {"mean_elevation_ms", perFrame(summary.elevation_ms)},
                        {"map", {{"directory", options.output_dir}, {"size", {map.size().x(), map.size().y()}}}}};
  report.update(scoreJson(io::scoreMap(map, options.inputs, point_truth, save.obstacle_height)));
  if (window)
    report["region"] = {{"window", options.region},
                        {"map", regionJson(map, *window, options.output_dir, options.inputs, point_truth, save.obstacle_height)}};
  if (options.compare) {
    report["methods"] = methodsJson(session.methodConfusions(), map.parameters().class_names);
    // The temporal map beside it: the same drive mapped without Eq. 6.7 (Fig. 6.6d, left).
    TerrainMap& temporal = session.temporalMap();
    temporal.shrinkToFit();
    const std::string temporal_dir = (fs::path(options.output_dir) / "temporal").string();
    io::saveTerrainMap(temporal, temporal_dir, save);
    io::writeMapImage(temporal, (fs::path(temporal_dir) / "map.png").string(), save.obstacle_height, 2);
    report["temporal_map"] = {{"directory", temporal_dir},
                              {"classification_rate", rate(io::scoreMap(temporal, options.inputs, point_truth, save.obstacle_height)
                                                               .terrain.classificationRate())}};
    if (window)
      report["region"]["temporal_map"] = regionJson(temporal, *window, temporal_dir, options.inputs, point_truth, save.obstacle_height);
  }
  const std::string report_path = options.report_file.empty() ? (fs::path(options.output_dir) / "report.json").string() : options.report_file;
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Mapped " << summary.mapped << " of " << summary.frames << " frames into " << options.output_dir << "/ ("
            << map.size().x() << " x " << map.size().y() << " cells); report: " << report_path << "\n";
}

void
setupMap(CLI::App& app)
{
  auto options = std::make_shared<MapOptions>();
  CLI::App* map = app.add_subcommand("map", "Drives or sequences → terrain + elevation map (spatio-temporal classification, §6.3–6.4)");
  map->add_option("inputs", options->inputs, "Drive directories or SemanticKITTI-style sequence folders, mapped in order into one map")
      ->required()
      ->check(CLI::ExistingPath);
  map->add_option("-m,--model", options->model_file, "Model of `pcl_terrain train -f lidar` (with --spatial for the CRF)")
      ->required()
      ->check(CLI::ExistingFile);
  map->add_option("--camera-model", options->camera_model_file, "Camera model on the same classes, fused where a frame has an image")
      ->check(CLI::ExistingFile);
  map->add_option("--object-model", options->object_model_file,
                  "Object model (train --objects): fills the map's object layer with the frames' objects (§6.6)")
      ->check(CLI::ExistingFile);
  map->add_flag("--spatial", options->spatial, "CRF and Eq. 6.7 before the map update (spatio-temporal; else temporal)");
  map->add_flag("--true-poses", options->true_poses, "Map at the simulator's true poses instead of odometry");
  map->add_flag("--compare", options->compare,
                "Score cell-wise, spatial, temporal and spatio-temporal classification per labelled frame (Tab. 6.1; needs --spatial)");
  map->add_option("--png-every", options->png_every, "Write OUTPUT/growth/map_NNNNNN.png after every N-th frame (0: never)")
      ->check(CLI::NonNegativeNumber);
  map->add_option("--region", options->region,
                  "X0,Y0,X1,Y1: also crop the finished map(s) to this window of the map frame, metres, as "
                  "OUTPUT/region.png (and OUTPUT/temporal/region.png with --compare) at 8 pixels per cell, scored alone")
      ->delimiter(',')
      ->expected(4);
  map->add_option("--labels", options->labels, "Label map of a sequence's .label files (default semantickitti)");
  map->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML; map: and elevation: sections)");
  map->add_option("-o,--output", options->output_dir, "Map directory (created if missing)")->required();
  map->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  map->footer(R"(Writes the map directory of docs/formats.md ("Map directory") and a report with the
classification rate of the final map against the inputs' truth: for drives, the first drive's true
terrain raster (the class under each map cell's centre; with odometry poses the drift counts
against the map) and, where the drive has one, elevation_rmse_m and obstacle precision/recall
against its true elevation raster; for sequences, their labelled points registered by their poses
(the majority class per map cell). Frames without labels are mapped but not scored. --compare adds
`methods` (the four rates of Tab. 6.1 on the same grid cells) and OUTPUT/temporal/, the map fused
without Eq. 6.7. --region adds `region`: the rates of the window alone, for each map written.

Examples:
  pcl_terrain map out/drive -m campus_crf.forest --spatial --compare -c samples/config/fx6_dataset2.yaml -o out/map
  pcl_terrain map out/drive -m campus_crf.forest --spatial --compare --region -2,4,2,12 -o out/map
  pcl_terrain map kitti/00 -m kitti.forest -c samples/config/semantickitti.yaml --png-every 1 -o out/kitti_map)");
  map->callback([options] { runMap(*options); });
}

const bool map_registered = registerCommand("map", &setupMap);

} // namespace
} // namespace pcl_terrain::apps
