// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// `pcl_terrain spatial`: cross-validated cell-wise against spatial classification (Tab. 5.1, 5.2)
// of labelled LiDAR clouds.

#include "command.h"
#include "confusion_report.h"
#include "input_files.h"

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/spatial_evaluation.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/io/atomic_file.h>
#include <pcl_terrain/io/cloud_reader.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace pcl_terrain::apps {

namespace {

using nlohmann::json;

struct SpatialOptions {
  std::vector<std::string> inputs;
  std::string config_file;
  io::CloudReadOptions read;
  std::vector<std::string> classes;
  int tile_cells{25};
  int folds{5};
  int trees{100};
  std::uint32_t seed{1};
  std::string report_file;
  std::string markdown_file;
};

/** Appearance of a cell for Eq. 5.1 when there is no camera: (I_μ, I_m, h_max) of Eq. 4.4. */
constexpr int appearance_columns[] = {5, 6, 0};

/** Cuts one frame's grid into square tiles of classifiable, scored cells. */
void
addTiles(const LidarGridFrame& frame,
         const std::vector<int>& cell_truth,
         const std::vector<int>& class_of_label,
         int tile_cells,
         std::vector<crf::CellTile>& tiles)
{
  const TerrainGrid& grid = frame.grid;
  std::vector<int> feature_row(static_cast<std::size_t>(grid.size()), -1);
  for (std::size_t r = 0; r < frame.features.cells.size(); ++r)
    feature_row[static_cast<std::size_t>(frame.features.cells[r])] = static_cast<int>(r);
  for (int row0 = 0; row0 < grid.rows(); row0 += tile_cells)
    for (int col0 = 0; col0 < grid.cols(); col0 += tile_cells) {
      const int rows = std::min(tile_cells, grid.rows() - row0), cols = std::min(tile_cells, grid.cols() - col0);
      std::vector<bool> is_variable(static_cast<std::size_t>(rows * cols), false);
      std::vector<int> cells;
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
          const int cell = (row0 + r) * grid.cols() + col0 + c;
          const int label = cell_truth[static_cast<std::size_t>(cell)];
          if (grid.isClassifiable(cell) && label != no_class && class_of_label[static_cast<std::size_t>(label)] != no_class) {
            is_variable[static_cast<std::size_t>(r * cols + c)] = true;
            cells.push_back(cell);
          }
        }
      if (cells.size() < 2)
        continue;
      crf::CellTile tile;
      tile.graph = crf::GridGraph(rows, cols, is_variable);
      tile.features.resize(static_cast<Eigen::Index>(cells.size()), lidar_feature_count);
      tile.appearance.resize(static_cast<Eigen::Index>(cells.size()), 3);
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto values = frame.features.values.row(feature_row[static_cast<std::size_t>(cells[i])]);
        tile.features.row(static_cast<Eigen::Index>(i)) = values;
        for (int a = 0; a < 3; ++a)
          tile.appearance(static_cast<Eigen::Index>(i), a) = values[appearance_columns[a]];
        tile.truth.push_back(class_of_label[static_cast<std::size_t>(cell_truth[static_cast<std::size_t>(cells[i])])]);
      }
      tiles.push_back(std::move(tile));
    }
}

std::string
percent(double rate)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << 100.0 * rate;
  return text.str();
}

void
runSpatial(SpatialOptions options)
{
  if (options.read.label_map.empty())
    options.read.label_map = driveLabelMap(options.inputs);
  const PipelineConfig config = options.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(options.config_file);
  const std::vector<std::string> inputs = expandInputs(options.inputs, {".pcd", ".bin"});
  LidarGridPipeline pipeline(config);

  std::vector<crf::CellTile> tiles;
  std::vector<std::string> label_names;
  std::vector<int> class_of_label;
  std::size_t cells = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const io::LabeledCloud labeled = io::readCloud(inputs[i], options.read);
    if (labeled.labels.empty())
      PCL_TERRAIN_THROW(InvalidInput, inputs[i] << ": has no labels; spatial evaluation needs ground truth");
    if (label_names.empty()) {
      label_names = labeled.class_names;
      class_of_label.assign(label_names.size(), no_class);
      for (std::size_t k = 0; k < options.classes.size(); ++k) {
        const auto found = std::find(label_names.begin(), label_names.end(), options.classes[k]);
        if (found == label_names.end())
          PCL_TERRAIN_THROW(InvalidParameter, "--classes: '" << options.classes[k] << "' is not a class of the label map ("
                                                            << inputs[i] << ")");
        class_of_label[static_cast<std::size_t>(found - label_names.begin())] = static_cast<int>(k);
      }
    }
    else if (labeled.class_names != label_names)
      PCL_TERRAIN_THROW(InvalidInput, inputs[i] << ": its label map differs from that of " << inputs.front());
    pipeline.reset();
    const LidarGridFrame frame = pipeline.process(labeled.cloud);
    const std::size_t before = tiles.size();
    addTiles(frame, majorityCellLabels(frame.grid, labeled.labels, static_cast<int>(label_names.size())), class_of_label,
             options.tile_cells, tiles);
    for (std::size_t t = before; t < tiles.size(); ++t)
      cells += static_cast<std::size_t>(tiles[t].graph.size());
    std::cout << "[" << i + 1 << "/" << inputs.size() << "] " << inputs[i] << ": " << tiles.size() - before
              << " tiles of scored cells\n"
              << std::flush;
  }
  std::vector<int> per_class(options.classes.size(), 0);
  for (const auto& tile : tiles)
    for (const int k : tile.truth)
      ++per_class[static_cast<std::size_t>(k)];
  std::cout << "Cross-validating over " << tiles.size() << " tiles (" << cells << " cells:";
  for (std::size_t k = 0; k < per_class.size(); ++k)
    std::cout << " " << options.classes[k] << " " << per_class[k];
  std::cout << "; " << options.folds << " folds)\n" << std::flush;

  const ModelSchema schema{"lidar", {lidar_feature_names.begin(), lidar_feature_names.end()}, options.classes};
  crf::SpatialEvaluationOptions evaluation;
  evaluation.folds = options.folds;
  evaluation.forest.tree_count = options.trees;
  evaluation.annealing.seed = options.seed;
  const crf::SpatialEvaluation result = crf::evaluateSpatial(tiles, schema, evaluation);

  const std::vector<std::pair<std::string, const ConfusionMatrix*>> rows{
      {"Cell-wise classification (random forest)", &result.cellwise},
      {"CRF with Eq. 5.1 (lambda " + std::to_string(result.contrast_search.lambda).substr(0, 4) + ", beta " +
           std::to_string(result.contrast_search.beta).substr(0, 4) + ")",
       &result.contrast},
      {"CRF with Eq. 5.2 (lambda " + std::to_string(result.adjacency_search.lambda).substr(0, 4) + ", beta " +
           std::to_string(result.adjacency_search.beta).substr(0, 4) + ")",
       &result.adjacency},
      {"MRF cell-wise (per-class Gaussians, Eq. 2.44)", &result.mrf_cellwise},
      {"MRF (Eq. 2.44 + 2.49, beta " + std::to_string(result.potts_beta).substr(0, 4) + ")", &result.mrf}};
  std::string table = "| method | classification rate (%) |";
  std::string separator = "|---|---|";
  for (const auto& name : options.classes) {
    table += " " + name + " (%) |";
    separator += "---|";
  }
  table += "\n" + separator + "\n";
  for (const auto& [name, confusion] : rows) {
    table += "| " + name + " | " + percent(confusion->classificationRate()) + " |";
    for (std::size_t k = 0; k < options.classes.size(); ++k)
      table += " " + percent(confusion->truePositiveRate(static_cast<int>(k))) + " |";
    table += "\n";
  }
  std::cout << "\n" << table;

  const json report{
      {"command", "spatial"},
      {"inputs", inputs},
      {"tiles", tiles.size()},
      {"cells", cells},
      {"folds", options.folds},
      {"classes", options.classes},
      {"cellwise_classification_rate", result.cellwise.classificationRate()},
      {"classification_rate", result.adjacency.classificationRate()},
      {"cellwise", confusionReport(result.cellwise, options.classes)},
      {"crf_eq_5_1", confusionReport(result.contrast, options.classes)},
      {"crf_eq_5_2", confusionReport(result.adjacency, options.classes)},
      {"mrf_cellwise", confusionReport(result.mrf_cellwise, options.classes)},
      {"mrf", confusionReport(result.mrf, options.classes)},
      {"parameters",
       {{"eq_5_1", {{"lambda", result.contrast_search.lambda}, {"beta", result.contrast_search.beta}}},
        {"eq_5_2", {{"lambda", result.adjacency_search.lambda}, {"beta", result.adjacency_search.beta}}},
        {"mrf", {{"beta", result.potts_beta}}}}}};
  if (!options.report_file.empty())
    io::writeTextAtomically(options.report_file, report.dump(2) + "\n");
  if (!options.markdown_file.empty())
    io::writeTextAtomically(options.markdown_file, table);
}

void
setupSpatial(CLI::App& app)
{
  auto options = std::make_shared<SpatialOptions>();
  CLI::App* spatial = app.add_subcommand(
      "spatial", "Cross-validated cell-wise vs spatial classification (CRF Eq. 5.1 / 5.2, MRF) of labelled clouds");
  spatial->add_option("inputs", options->inputs, "Labelled PCD or .bin (+ .label) files, folders of them, or drive directories")
      ->required()
      ->check(CLI::ExistingPath);
  spatial->add_option("--classes", options->classes, "Classes to score, as named by the label map (comma separated)")
      ->required()
      ->delimiter(',');
  spatial->add_option("-c,--config", options->config_file, "Pipeline parameters (YAML, docs/parameters.md)");
  spatial->add_option("--labels", options->read.label_map, "Label map: semantickitti, rellis3d, fx6sim or a YAML file");
  spatial->add_option("--intensity-scale", options->read.intensity_scale, "Multiply intensities by this")
      ->check(CLI::PositiveNumber);
  spatial->add_option("--tile-cells", options->tile_cells,
                      "Side of the square tiles the grids are cut into, cells; tiles are the units of the folds")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  spatial->add_option("--folds", options->folds, "Cross-validation folds")->capture_default_str()->check(CLI::Range(2, 100));
  spatial->add_option("--trees", options->trees, "Trees of the random forest")->capture_default_str()->check(CLI::Range(1, 1000));
  spatial->add_option("--seed", options->seed, "Seed of the annealing")->capture_default_str();
  spatial->add_option("--report", options->report_file, "JSON report: classification_rate (CRF, Eq. 5.2), "
                                                        "cellwise_classification_rate, per method the rates and confusion matrix");
  spatial->add_option("--markdown", options->markdown_file, "The results table as Markdown");
  spatial->footer(R"(Each grid is cut into tiles; the folds split whole tiles, never the cells of one tile. Per fold a
forest on the 11 LiDAR features (Eq. 4.4) is trained on the other folds, and its held-out cell
probabilities are refined by the CRF with Eq. 5.1 (appearance: I_mean, I_median, h_max, as there is
no camera) and Eq. 5.2 (adjacency counted on the training folds), and by the MRF baseline.

Examples:
  pcl_terrain spatial ../shared/data/semantickitti-00-mini/velodyne/00000{0,1}.bin -c samples/config/semantickitti.yaml \
      --classes road,sidewalk,parking,terrain,vegetation --report out/spatial_kitti.json --markdown out/spatial_kitti.md)");
  spatial->callback([options] { runSpatial(*options); });
}

const bool registered = registerCommand(&setupSpatial);

} // namespace
} // namespace pcl_terrain::apps
