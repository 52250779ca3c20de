// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain classify`: point clouds → cell-wise class probabilities with a trained forest (§4.3.4).

#include "command.h"
#include "input_files.h"

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/grid_output.h>
#include <pcl_terrain/io/model_io.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/io/training_data.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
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
  std::string output_dir{"classify_output"};
  std::string config_file;
  std::string report_file;
  io::CloudReadOptions read;
  bool sequence{false};
  bool no_png{false};
  bool save_cloud{false};
};

nlohmann::json
processInput(const std::string& input,
             const std::string& stem,
             const ClassifyOptions& options,
             const RandomForest& forest,
             LidarGridPipeline& pipeline)
{
  const io::LabeledCloud labelled = io::readCloud(input, options.read);
  const LidarGridFrame frame = pipeline.process(labelled.cloud);
  const TerrainGrid& grid = frame.grid;
  const auto& classes = forest.schema().class_names;
  const int k = static_cast<int>(classes.size());

  // Classify the classifiable cells; obstacle cells get the display class "obstacle".
  std::vector<int> rows;
  for (std::size_t i = 0; i < frame.features.cells.size(); ++i)
    if (grid.isClassifiable(frame.features.cells[i]))
      rows.push_back(static_cast<int>(i));
  FeatureMatrix samples(static_cast<Eigen::Index>(rows.size()), lidar_feature_count);
  for (std::size_t r = 0; r < rows.size(); ++r)
    samples.row(static_cast<Eigen::Index>(r)) = frame.features.values.row(rows[r]);
  const auto start = std::chrono::steady_clock::now();
  const FeatureMatrix probabilities = rows.empty() ? FeatureMatrix(0, k) : forest.probabilities(samples);
  const double classify_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::vector<std::string> display_classes = classes;
  auto obstacle = std::find(display_classes.begin(), display_classes.end(), obstacle_class_name);
  if (obstacle == display_classes.end())
    obstacle = display_classes.insert(display_classes.end(), obstacle_class_name);
  const int obstacle_index = static_cast<int>(obstacle - display_classes.begin());
  std::vector<int> predicted(static_cast<std::size_t>(grid.size()), no_class);
  for (int c = 0; c < grid.size(); ++c)
    if (grid.isObstacle(c))
      predicted[static_cast<std::size_t>(c)] = obstacle_index;

  std::ostringstream csv;
  csv << "cell,row,col,x,y,predicted";
  for (const auto& name : classes)
    csv << ",p_" << name;
  csv << "\n" << std::setprecision(6);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int cell = frame.features.cells[static_cast<std::size_t>(rows[r])];
    Eigen::Index best = 0;
    probabilities.row(static_cast<Eigen::Index>(r)).maxCoeff(&best);
    predicted[static_cast<std::size_t>(cell)] = static_cast<int>(best);
    const Eigen::Vector3f centre = grid.cellCentre(cell);
    csv << cell << ',' << cell / grid.cols() << ',' << cell % grid.cols() << ',' << centre.x() << ',' << centre.y() << ','
        << classes[static_cast<std::size_t>(best)];
    for (int j = 0; j < k; ++j)
      csv << ',' << probabilities(static_cast<Eigen::Index>(r), j);
    csv << '\n';
  }
  const fs::path out = options.output_dir;
  nlohmann::json outputs;
  const std::string csv_path = (out / (stem + ".probabilities.csv")).string();
  io::writeTextAtomically(csv_path, csv.str());
  outputs["probabilities_csv"] = csv_path;

  // Ground truth in the model's classes, when the cloud has labels.
  nlohmann::json report{{"input", input}, {"status", "ok"}, {"classified_cells", rows.size()}, {"classify_ms", classify_ms}};
  std::vector<int> truth_cells;
  if (!labelled.labels.empty()) {
    const std::vector<int> truth = majorityCellLabels(grid, labelled.labels, static_cast<int>(labelled.class_names.size()));
    truth_cells.assign(truth.size(), no_class);
    for (std::size_t c = 0; c < truth.size(); ++c)
      if (truth[c] != no_class) {
        const auto& name = labelled.class_names[static_cast<std::size_t>(truth[c])];
        const auto it = std::find(display_classes.begin(), display_classes.end(), name);
        if (it != display_classes.end())
          truth_cells[c] = static_cast<int>(it - display_classes.begin());
      }
    ConfusionMatrix confusion(k);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto cell = static_cast<std::size_t>(frame.features.cells[static_cast<std::size_t>(rows[r])]);
      if (truth_cells[cell] != no_class && truth_cells[cell] < k)
        confusion.add(truth_cells[cell], predicted[cell]);
    }
    if (confusion.counts().sum() > 0) {
      report["classification_rate"] = confusion.classificationRate();
      report["accuracy"] = confusion.accuracy();
    }
  }
  if (!options.no_png) {
    GridImageOptions image_options;
    image_options.pixels_per_cell = std::clamp(1000 / std::max(grid.rows(), grid.cols()), 1, 8);
    std::vector<cv::Mat> panels{grid_image::classes(grid, predicted, display_classes, "predicted", image_options)};
    if (!truth_cells.empty())
      panels.push_back(grid_image::classes(grid, truth_cells, display_classes, "ground truth", image_options));
    const std::string png_path = (out / (stem + ".classes.png")).string();
    grid_image::writePng(png_path, grid_image::composePanels(panels));
    outputs["png"] = png_path;
  }
  if (options.save_cloud) {
    // Every point carries the class predicted for its cell (-1: not classified).
    std::vector<int> point_classes(labelled.cloud->size(), no_class);
    for (int c = 0; c < grid.size(); ++c)
      for (const auto index : grid.pointIndices(c))
        point_classes[static_cast<std::size_t>(index)] = predicted[static_cast<std::size_t>(c)];
    const std::string cloud_path = (out / (stem + ".classified.pcd")).string();
    io::writeGridCloud(cloud_path, *labelled.cloud, frame.kept, grid, point_classes);
    outputs["cloud_pcd"] = cloud_path;
  }
  report["outputs"] = outputs;
  std::cout << "  " << rows.size() << " cells classified in " << std::fixed << std::setprecision(3) << classify_ms << " ms";
  if (report.contains("classification_rate"))
    std::cout << "; classification rate " << std::setprecision(1) << 100.0 * report["classification_rate"].get<double>()
              << " % against the cloud's labels";
  std::cout << "\n";
  return report;
}

void
runClassify(const ClassifyOptions& options)
{
  const RandomForest forest = io::readForest(options.model_file);
  forest.requireFeatures(io::lidar_feature_set,
                         std::vector<std::string>(lidar_feature_names.begin(), lidar_feature_names.end()));
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  const std::vector<std::string> inputs = expandInputs(options.inputs, {".pcd", ".bin"});
  createOutputDirectory(options.output_dir);
  LidarGridPipeline pipeline(config);
  const std::vector<std::string> stems = uniqueStems(inputs);
  nlohmann::json entries = nlohmann::json::array();
  const std::size_t failed = processEachInput(
      inputs,
      [&](std::size_t i) {
        if (!options.sequence)
          pipeline.reset();
        entries.push_back(processInput(inputs[i], stems[i], options, forest, pipeline));
      },
      [&](std::size_t i, const std::string& message) {
        entries.push_back({{"input", inputs[i]}, {"status", "failed"}, {"error", message}});
      });
  const std::string report_path =
      options.report_file.empty() ? (fs::path(options.output_dir) / "report.json").string() : options.report_file;
  const nlohmann::json report{{"command", "classify"},       {"model", options.model_file},
                              {"classes", forest.schema().class_names}, {"inputs", inputs.size()},
                              {"failed", failed},            {"frames", entries}};
  io::writeTextAtomically(report_path, report.dump(2) + "\n");
  std::cout << "Classified " << inputs.size() - failed << " of " << inputs.size() << " clouds into " << options.output_dir
            << "/; report: " << report_path << "\n";
  if (failed > 0)
    PCL_TERRAIN_THROW(InvalidInput, failed << " of " << inputs.size() << " inputs failed (listed above); the others were written");
}

void
setupClassify(CLI::App& app)
{
  auto options = std::make_shared<ClassifyOptions>();
  CLI::App* classify = app.add_subcommand("classify", "Point clouds → per-cell class probabilities with a LiDAR forest (§4.3.4)");
  classify->add_option("inputs", options->inputs, "PCD or .bin files, or folders of them")->required()->check(CLI::ExistingPath);
  classify->add_option("-m,--model", options->model_file, "Model of `pcl_terrain train -f lidar`")
      ->required()
      ->check(CLI::ExistingFile);
  classify->add_option("-o,--output", options->output_dir, "Output folder (created if missing)")->capture_default_str();
  classify->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML)");
  classify->add_option("--labels", options->read.label_map, "Label map of the clouds' labels (for the rate)");
  classify->add_option("--intensity-scale", options->read.intensity_scale, "Multiply intensities by this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  classify->add_flag("--sequence", options->sequence, "Inputs are consecutive frames: track the ground plane");
  classify->add_flag("--save-cloud", options->save_cloud, "Also write the cloud with each point's predicted class (.classified.pcd)");
  classify->add_flag("--no-png", options->no_png, "Do not draw the bird's-eye PNG");
  classify->add_option("--report", options->report_file, "JSON summary (default: OUTPUT/report.json)");
  classify->footer(R"(Outputs, per input STEM: STEM.probabilities.csv (one row per classifiable cell: centre,
predicted class, p(y|x) per class), STEM.classes.png (predicted classes from above, beside the
ground truth when the cloud has labels), optionally STEM.classified.pcd (field `label` = the
class index predicted for the point's cell, -1 none); report.json with the classification rate
against the clouds' labels where they have them.

Examples:
  pcl_terrain classify samples/data/fx6_campus_frame.pcd -m campus.forest -o out/classified
  pcl_terrain classify ../shared/data/semantickitti-00-mini/velodyne -m kitti.forest \
      -c samples/config/semantickitti.yaml --sequence --save-cloud -o out/kitti_classified)");
  classify->callback([options] { runClassify(*options); });
}

const bool registered = registerCommand(&setupClassify);

} // namespace
} // namespace pcl_terrain::apps
