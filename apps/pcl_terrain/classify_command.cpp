// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain classify`: point clouds or drives → cell-wise class probabilities with a trained
// forest (§4.3.4), fused with a camera forest (§4.5), refined by the model's CRF (§5.3); or, with
// --objects, the objects above the ground classified by an object forest (§6.6).

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/classifier_io.h>
#include <pcl_terrain/io/frame_source.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/frame_objects.h>
#include <pcl_terrain/pipeline/terrain_classifier.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

namespace fs = std::filesystem;

struct ClassifyOptions {
  std::vector<std::string> inputs;
  std::string model_file;
  std::string camera_model_file;
  std::string fusion{"weighted"};
  float fusion_k{0.5f};
  bool spatial{false};
  std::string output_dir{"classify_output"};
  std::string config_file;
  std::string report_file;
  io::CloudReadOptions read;
  bool sequence{false};
  bool no_png{false};
  bool save_cloud{false};
  bool objects{false};
};

/** The classification rate of `predicted` on the cells with a truth among the model's k classes. */
nlohmann::json
rateAgainst(const std::vector<int>& truth, const std::vector<int>& predicted, int k)
{
  ConfusionMatrix confusion(k);
  for (std::size_t c = 0; c < truth.size(); ++c)
    if (truth[c] != no_class && truth[c] < k && predicted[c] != no_class && predicted[c] < k)
      confusion.add(truth[c], predicted[c]);
  return confusion.counts().sum() > 0 ? nlohmann::json(confusion.classificationRate()) : nlohmann::json(nullptr);
}

nlohmann::json
processFrame(const SourceFrame& source, const ClassifyOptions& options, const TerrainClassifier& classifier, LidarGridPipeline& pipeline)
{
  const LidarGridFrame frame = pipeline.process(source.cloud);
  const TerrainGrid& grid = frame.grid;
  const TerrainClassification result =
      source.camera ? classifier.classify(frame, source.image, *source.camera) : classifier.classify(frame);
  const auto& classes = classifier.lidarForest().schema().class_names;
  const int k = static_cast<int>(classes.size());

  // Obstacle cells are shown as the display class "obstacle".
  std::vector<std::string> display_classes = classes;
  auto obstacle = std::find(display_classes.begin(), display_classes.end(), obstacle_class_name);
  if (obstacle == display_classes.end())
    obstacle = display_classes.insert(display_classes.end(), obstacle_class_name);
  const int obstacle_index = static_cast<int>(obstacle - display_classes.begin());
  const auto display = [&](std::vector<int> cells) {
    for (int c = 0; c < grid.size(); ++c)
      if (grid.isObstacle(c))
        cells[static_cast<std::size_t>(c)] = obstacle_index;
    return cells;
  };
  const std::vector<int> cellwise = display(result.cellwise);
  const std::vector<int> spatial = result.spatial.empty() ? std::vector<int>() : display(result.spatial);
  const std::vector<int>& final_classes = spatial.empty() ? cellwise : spatial;

  const fs::path out = options.output_dir;
  nlohmann::json outputs;
  const std::string csv_path = (out / (source.stem + ".probabilities.csv")).string();
  io::writeTextAtomically(csv_path, io::probabilityTableCsv(grid, result.cellwise, result.probabilities.values, classes, result.spatial,
                                                               result.spatial_probabilities));
  outputs["probabilities_csv"] = csv_path;

  nlohmann::json report{{"input", source.name},
                        {"status", "ok"},
                        {"lidar_cells", result.lidar_cells},
                        {"camera_cells", result.camera_cells},
                        {"lidar_ms", result.lidar_ms},
                        {"camera_ms", result.camera_ms}};
  if (!spatial.empty())
    report["crf"] = {{"variables", result.crf_variables},
                     {"crf_ms", result.crf_ms},
                     {"initial_energy", result.inference.initial_energy},
                     {"energy", result.inference.energy},
                     {"iterations", result.inference.iterations}};
  std::vector<int> truth;
  if (!source.labels.empty()) {
    truth = majorityCellLabels(grid, source.labels, source.class_names, display_classes);
    report["classification_rate"] = rateAgainst(truth, final_classes, k);
    if (!spatial.empty())
      report["cellwise_classification_rate"] = rateAgainst(truth, cellwise, k);
  }
  if (!options.no_png) {
    GridImageOptions image_options;
    image_options.pixels_per_cell = std::clamp(1000 / std::max(grid.rows(), grid.cols()), 1, 8);
    std::vector<cv::Mat> panels{grid_image::classes(grid, cellwise, display_classes, "cell-wise", image_options)};
    if (!spatial.empty())
      panels.push_back(grid_image::classes(grid, spatial, display_classes, "CRF", image_options));
    if (!truth.empty())
      panels.push_back(grid_image::classes(grid, truth, display_classes, "ground truth", image_options));
    const std::string png_path = (out / (source.stem + ".classes.png")).string();
    grid_image::writePng(png_path, grid_image::composePanels(panels));
    outputs["png"] = png_path;
    if (!source.image.empty() && !result.patches.empty()) {
      const std::string overlay_path = (out / (source.stem + ".camera.png")).string();
      grid_image::writePng(overlay_path, grid_image::cameraOverlay(source.image, result.patches, final_classes,
                                                                   display_classes, spatial.empty() ? "cell-wise" : "CRF"));
      outputs["camera_png"] = overlay_path;
    }
  }
  if (options.save_cloud) {
    // Every point carries the class of its cell (-1: not classified).
    std::vector<int> point_classes(source.cloud->size(), no_class);
    for (int c = 0; c < grid.size(); ++c)
      for (const auto index : grid.pointIndices(c))
        point_classes[static_cast<std::size_t>(index)] = final_classes[static_cast<std::size_t>(c)];
    const std::string cloud_path = (out / (source.stem + ".classified.pcd")).string();
    io::writeGridCloud(cloud_path, *source.cloud, frame.kept, grid, point_classes);
    outputs["cloud_pcd"] = cloud_path;
  }
  report["outputs"] = outputs;
  std::cout << "  " << result.lidar_cells << " LiDAR cells in " << std::fixed << std::setprecision(3) << result.lidar_ms << " ms";
  if (result.camera_cells > 0)
    std::cout << ", " << result.camera_cells << " camera cells in " << result.camera_ms << " ms";
  if (!spatial.empty())
    std::cout << ", CRF over " << result.crf_variables << " cells in " << result.crf_ms << " ms";
  if (report.contains("classification_rate") && !report["classification_rate"].is_null())
    std::cout << "; classification rate " << std::setprecision(1) << 100.0 * report["classification_rate"].get<double>()
              << " % against the labels";
  std::cout << "\n";
  return report;
}

/** One object of objectsJson(): its box in the ground frame, class and distribution. */
nlohmann::json
objectJson(const ClassifiedObjects& objects, std::size_t o, const std::vector<std::string>& classes)
{
  const UprightBox& box = objects.detected.features.boxes[o];
  nlohmann::json footprint = nlohmann::json::array();
  for (const auto& corner : box.footprint())
    footprint.push_back({corner.x(), corner.y()});
  nlohmann::json probabilities;
  for (std::size_t c = 0; c < classes.size(); ++c)
    probabilities[classes[c]] = objects.probabilities(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(c));
  return {{"object", o},
          {"points", objects.detected.clusters[o].indices.size()},
          {"box", {{"centre", {box.centre.x(), box.centre.y()}},
                   {"yaw_rad", box.yaw_rad},
                   {"length_m", box.length_m},
                   {"width_m", box.width_m},
                   {"height_m", box.height_m},
                   {"footprint", footprint}}},
          {"class", classes[static_cast<std::size_t>(objects.classes[o])]},
          {"probabilities", probabilities}};
}

/** `--objects`: one frame's objects → STEM.objects.csv, .json, .pcd and .png (from above, and
 * over the camera image where the frame has one with a calibrated camera). */
nlohmann::json
processObjectFrame(const SourceFrame& source, const ClassifyOptions& options, ObjectClassifier& classifier,
                   LidarGridPipeline& pipeline)
{
  const LidarGridFrame frame = pipeline.process(source.cloud);
  const ClassifiedObjects objects = classifyObjects(frame, classifier);
  const std::vector<std::string>& classes = classifier.classNames();
  const fs::path out = options.output_dir;
  const auto path = [&](const char* suffix) { return (out / (source.stem + suffix)).string(); };
  nlohmann::json outputs{{"csv", path(".objects.csv")}, {"json", path(".objects.json")}, {"pcd", path(".objects.pcd")}};
  io::writeTextAtomically(path(".objects.csv"), io::objectTableCsv(objects, classes));
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t o = 0; o < objects.classes.size(); ++o)
    list.push_back(objectJson(objects, o, classes));
  io::writeTextAtomically(path(".objects.json"),
                          nlohmann::json{{"input", source.name}, {"frame", "ground (x forward, y left, z up), metres"},
                                         {"classes", classes}, {"objects", list}}
                                  .dump(2) +
                              "\n");
  io::writeObjectCloud(path(".objects.pcd"), *frame.valid, objects.detected.clusters);
  if (!options.no_png) {
    std::vector<cv::Mat> panels{
        grid_image::objectsFromAbove(*frame.valid, frame.ground.ground_T_sensor, objects, classes)};
    if (!source.image.empty() && source.camera)
      panels.push_back(grid_image::objectsOverCamera(source.image, *source.camera, frame.ground.ground_T_sensor,
                                                     objects, classes));
    grid_image::writePng(path(".objects.png"), grid_image::composePanels(panels));
    outputs["png"] = path(".objects.png");
  }
  std::cout << "  " << objects.classes.size() << " objects (" << objects.detected.candidates.size()
            << " points above the ground) in " << std::fixed << std::setprecision(3)
            << objects.detect_ms + objects.classify_ms << " ms\n";
  return {{"input", source.name},
          {"status", "ok"},
          {"objects", objects.classes.size()},
          {"candidates", objects.detected.candidates.size()},
          {"detect_ms", objects.detect_ms},
          {"classify_ms", objects.classify_ms},
          {"outputs", outputs}};
}

/** Runs `process` on every frame of the inputs (the ground plane tracked along a run) and writes
 * the report; `report` holds the command's own fields, `features` is the model's LiDAR feature set. */
void
classifyFrames(const ClassifyOptions& options, const FrameSource& sources, nlohmann::json report,
               const LidarFeatureSet& features,
               const std::function<nlohmann::json(const SourceFrame&, LidarGridPipeline&)>& process)
{
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  const std::vector<std::string> names = sources.names();
  createOutputDirectory(options.output_dir);
  LidarGridPipeline pipeline(config);
  pipeline.setFeatureSet(features);
  nlohmann::json entries = nlohmann::json::array();
  const std::size_t failed = processEachInput(
      names,
      [&](std::size_t i) {
        const SourceFrame frame = sources.read(i);
        // The ground plane is tracked along a drive's frames (and cloud files with --sequence).
        if (!frame.continues_previous)
          pipeline.reset();
        entries.push_back(process(frame, pipeline));
      },
      [&](std::size_t i, const std::string& message) {
        entries.push_back({{"input", names[i]}, {"status", "failed"}, {"error", message}});
      });
  const std::string report_path =
      options.report_file.empty() ? (fs::path(options.output_dir) / "report.json").string() : options.report_file;
  report["inputs"] = names.size();
  report["failed"] = failed;
  report["frames"] = entries;
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Classified " << names.size() - failed << " of " << names.size() << " frames into " << options.output_dir
            << "/; report: " << report_path << "\n";
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " of " << names.size() << " inputs failed (listed above); the others were written");
}

void
runObjectClassify(const ClassifyOptions& options)
{
  if (options.spatial || !options.camera_model_file.empty() || options.save_cloud)
    PCL_TERRAIN_THROW(InvalidParameter, "classify --objects: --spatial, --camera-model and --save-cloud are for terrain "
                                        "models; expected only an object model (-m) and its inputs");
  ObjectClassifier classifier = *io::readObjectClassifier(options.model_file);
  const FrameSource sources = io::openFrameSource(options.inputs, {options.read, !options.no_png, options.sequence});
  classifyFrames(options, sources,
                 {{"command", "classify"}, {"objects", true}, {"model", options.model_file}, {"classes", classifier.classNames()}},
                 LidarFeatureSet(), [&](const SourceFrame& frame, LidarGridPipeline& pipeline) {
                   return processObjectFrame(frame, options, classifier, pipeline);
                 });
}

void
runClassify(const ClassifyOptions& options)
{
  if (options.objects) {
    runObjectClassify(options);
    return;
  }
  const TerrainClassifier classifier = io::readTerrainClassifier(
      {options.model_file, options.camera_model_file, options.spatial,
       options.fusion == "max" ? FusionMethod::maximum : FusionMethod::weighted_sum, options.fusion_k});
  const FrameSource sources = io::openFrameSource(options.inputs, {options.read, classifier.usesImage(), options.sequence});
  nlohmann::json report{{"command", "classify"},
                        {"model", options.model_file},
                        {"classes", classifier.lidarForest().schema().class_names},
                        {"spatial", options.spatial}};
  if (!options.camera_model_file.empty())
    report["camera_model"] = {{"file", options.camera_model_file}, {"fusion", options.fusion}, {"k", options.fusion_k}};
  classifyFrames(options, sources, report, classifier.lidarFeatureSet(), [&](const SourceFrame& frame, LidarGridPipeline& pipeline) {
    return processFrame(frame, options, classifier, pipeline);
  });
}

void
setupClassify(CLI::App& app)
{
  auto options = std::make_shared<ClassifyOptions>();
  CLI::App* classify = app.add_subcommand(
      "classify", "Clouds or drives → per-cell class probabilities: LiDAR forest, camera fusion (§4.5), CRF (§5.3)");
  classify->add_option("inputs", options->inputs, "PCD or .bin files, folders of them, or drive directories")
      ->required()
      ->check(CLI::ExistingPath);
  classify->add_option("-m,--model", options->model_file, "Model of `pcl_terrain train -f lidar` (with --spatial for the CRF)")
      ->required()
      ->check(CLI::ExistingFile);
  classify->add_option("--camera-model", options->camera_model_file,
                       "Camera model of `pcl_terrain train -f lbp|ltp|tsurf` on the same classes: fused with the LiDAR "
                       "where a drive frame has an image")
      ->check(CLI::ExistingFile);
  classify->add_option("--fusion", options->fusion, "weighted (Eq. 4.11) or max (Eq. 4.12)")
      ->capture_default_str()
      ->check(CLI::IsMember({"weighted", "max"}));
  classify->add_option("--fusion-k", options->fusion_k, "Camera weight k of the weighted sum")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 1.0f));
  classify->add_flag("--spatial", options->spatial, "Refine the cells with the model's CRF (train --spatial)");
  classify->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")->capture_default_str();
  classify->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML)");
  classify->add_option("--labels", options->read.label_map, "Label map of the clouds' labels (for the rate)");
  classify->add_option("--intensity-scale", options->read.intensity_scale, "Multiply intensities by this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  classify->add_flag("--sequence", options->sequence,
                     "Cloud files are consecutive frames: track the ground plane (always so along a drive)");
  classify->add_flag("--save-cloud", options->save_cloud, "Also write the cloud with each point's class (.classified.pcd)");
  classify->add_flag("--no-png", options->no_png, "Do not draw the PNGs");
  classify->add_flag("--objects", options->objects,
                     "-m is an object model (train --objects): per frame the objects above the ground, classified (§6.6)");
  classify->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  classify->footer(R"(Outputs, per frame STEM (a cloud's file stem, or DRIVE_NNNNNN): STEM.probabilities.csv (one row
per classified cell: centre, predicted class, p(y|x) per class; with --spatial also the CRF's
class and the Eq. 6.7 probabilities p_crf_*), STEM.classes.png (from above: cell-wise, CRF,
ground truth where labelled), STEM.camera.png (the classes over the camera image, for drive
frames with an image), optionally STEM.classified.pcd (field `label` = the class index of the
point's cell, -1 none); report.json with, per frame, the classification rate against the
labels (after the CRF with --spatial, and cellwise_classification_rate before it).
With --objects: STEM.objects.csv and STEM.objects.json (one entry per cluster: its upright box
in the ground frame — centre, yaw, length, width, height, footprint — class and p(y|x) per
class), STEM.objects.pcd (field `object` = the point's cluster, -1 none) and STEM.objects.png
(the boxes from above, and over the camera image for drive frames with one).

Examples:
  pcl_terrain classify samples/data/fx6_campus_frame.pcd -m campus.forest -o out/classified
  pcl_terrain classify out/drive -m lidar.forest --camera-model ltp.forest --fusion weighted -o out/fused
  pcl_terrain classify out/drive -m campus_crf.forest --spatial -c samples/config/fx6_dataset2.yaml -o out/crf
  pcl_terrain classify ../shared/data/semantickitti-00-mini/velodyne -m kitti.forest \
      -c samples/config/semantickitti.yaml --sequence --save-cloud -o out/kitti_classified
  pcl_terrain classify out/park_2 --objects -m objects.forest -o out/objects)");
  classify->callback([options] { runClassify(*options); });
}

const bool classify_registered = registerCommand("classify", &setupClassify);

} // namespace
} // namespace pcl_terrain::apps
