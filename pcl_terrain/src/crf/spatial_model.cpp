// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/spatial_model.h>

#include <algorithm>
#include <map>
#include <utility>

namespace pcl_terrain::crf {

const char*
appearanceName(Appearance appearance)
{
  return appearance == Appearance::mean_rgb ? "mean_rgb" : "lidar";
}

Appearance
appearanceFromName(const std::string& name)
{
  if (name == appearanceName(Appearance::lidar))
    return Appearance::lidar;
  if (name == "mean_rgb")
    return Appearance::mean_rgb;
  PCL_TERRAIN_THROW(InvalidParameter, "appearance '" << name << "'; expected lidar or mean_rgb");
}

void
SpatialModel::validate(int classes) const
{
  constexpr const char* where = "pcl_terrain::crf::SpatialModel";
  check::greater(where, "lambda", lambda, 0.0);
  check::atLeast(where, "beta", beta, 0.0);
  annealing.validate("annealing.");
  adjacency.validate(classes);
}

SpatialClassification
classifySpatially(const SpatialModel& model,
                  const GridGraph& graph,
                  const Eigen::MatrixXd& probabilities,
                  const Eigen::MatrixXd& appearance)
{
  model.validate(static_cast<int>(probabilities.cols()));
  const GridCrf crf = model.energy == PairwiseEnergy::contrast
                          ? GridCrf::contrast(graph, probabilities, appearance, model.lambda, model.beta)
                          : GridCrf::adjacency(graph, probabilities, model.adjacency, model.lambda, model.beta);
  SpatialClassification result;
  result.cellwise = initialLabels(crf);
  result.inference = anneal(crf, model.annealing);
  result.probabilities = recomputeProbabilities(graph, probabilities, result.inference.labels, model.adjacency);
  return result;
}

void
foldTrainingCells(const std::vector<CellTile>& tiles, int folds, int fold, FeatureMatrix& features, std::vector<int>& labels)
{
  Eigen::Index rows = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t)
    if (static_cast<int>(t) % folds != fold)
      rows += tiles[t].features.rows();
  features.resize(rows, tiles.front().features.cols());
  labels.clear();
  Eigen::Index row = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t)
    if (static_cast<int>(t) % folds != fold) {
      features.middleRows(row, tiles[t].features.rows()) = tiles[t].features;
      row += tiles[t].features.rows();
      labels.insert(labels.end(), tiles[t].truth.begin(), tiles[t].truth.end());
    }
}

std::vector<CellTile>
tilesFromSamples(const SampleSet& samples,
                 int grid_rows,
                 int grid_cols,
                 int tile_cells,
                 Appearance appearance,
                 const SampleSet* rgb,
                 Neighbourhood neighbourhood)
{
  constexpr const char* where = "pcl_terrain::crf::tilesFromSamples";
  check::atLeast(where, "tile_cells", tile_cells, 0);
  if (appearance == Appearance::mean_rgb && rgb == nullptr)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the mean_rgb appearance needs the mean_rgb samples");
  const int cells_per_grid = grid_rows * grid_cols;

  // Appearance per (grid name, cell).
  std::map<std::pair<std::string, int>, Eigen::Index> rgb_row;
  if (appearance == Appearance::mean_rgb)
    for (int r = 0; r < rgb->size(); ++r)
      rgb_row[{rgb->group_names[static_cast<std::size_t>(rgb->groups[static_cast<std::size_t>(r)])],
               rgb->cells[static_cast<std::size_t>(r)]}] = r;
  if (appearance == Appearance::lidar && samples.schema.feature_set != lidar_feature_set)
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the LiDAR appearance needs LiDAR samples, not "
                                            << samples.schema.feature_set);

  // The rows of each grid, by cell.
  std::vector<std::vector<int>> rows_of_group(samples.group_names.size());
  for (int r = 0; r < samples.size(); ++r) {
    const int cell = samples.cells[static_cast<std::size_t>(r)];
    if (cell < 0 || cell >= cells_per_grid)
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] sample " << r << " has cell " << cell << ", outside the "
                                              << grid_rows << " x " << grid_cols << " grid");
    rows_of_group[static_cast<std::size_t>(samples.groups[static_cast<std::size_t>(r)])].push_back(r);
  }

  const int side_rows = tile_cells > 0 ? tile_cells : grid_rows, side_cols = tile_cells > 0 ? tile_cells : grid_cols;
  std::vector<CellTile> tiles;
  for (std::size_t g = 0; g < rows_of_group.size(); ++g) {
    std::vector<int> row_of_cell(static_cast<std::size_t>(cells_per_grid), -1);
    std::vector<Eigen::Index> appearance_row(static_cast<std::size_t>(cells_per_grid), -1);
    for (const int r : rows_of_group[g]) {
      const int cell = samples.cells[static_cast<std::size_t>(r)];
      if (appearance == Appearance::mean_rgb) {
        const auto found = rgb_row.find({samples.group_names[g], cell});
        if (found == rgb_row.end())
          continue;
        appearance_row[static_cast<std::size_t>(cell)] = found->second;
      }
      row_of_cell[static_cast<std::size_t>(cell)] = r;
    }
    for (int row0 = 0; row0 < grid_rows; row0 += side_rows)
      for (int col0 = 0; col0 < grid_cols; col0 += side_cols) {
        const int rows = std::min(side_rows, grid_rows - row0), cols = std::min(side_cols, grid_cols - col0);
        std::vector<bool> is_variable(static_cast<std::size_t>(rows * cols), false);
        std::vector<int> members;
        for (int r = 0; r < rows; ++r)
          for (int c = 0; c < cols; ++c) {
            const int cell = (row0 + r) * grid_cols + col0 + c;
            if (row_of_cell[static_cast<std::size_t>(cell)] >= 0) {
              is_variable[static_cast<std::size_t>(r * cols + c)] = true;
              members.push_back(cell);
            }
          }
        if (members.size() < 2)
          continue;
        CellTile tile;
        tile.graph = GridGraph(rows, cols, is_variable, neighbourhood);
        tile.group = samples.group_names[g];
        tile.features.resize(static_cast<Eigen::Index>(members.size()), samples.values.cols());
        tile.appearance.resize(static_cast<Eigen::Index>(members.size()), 3);
        for (std::size_t i = 0; i < members.size(); ++i) {
          const auto cell = static_cast<std::size_t>(members[i]);
          const auto row = static_cast<Eigen::Index>(i);
          const int sample = row_of_cell[cell];
          tile.features.row(row) = samples.values.row(sample);
          for (int a = 0; a < 3; ++a)
            tile.appearance(row, a) =
                appearance == Appearance::mean_rgb ? mean_rgb_appearance_scale * rgb->values(appearance_row[cell], a)
                                                   : samples.values(sample, lidar_appearance_columns[static_cast<std::size_t>(a)]);
          tile.truth.push_back(samples.labels[static_cast<std::size_t>(sample)]);
        }
        tiles.push_back(std::move(tile));
      }
  }
  return tiles;
}

std::vector<LabelledGrid>
heldOutProbabilities(const std::vector<CellTile>& tiles,
                     const ModelSchema& schema,
                     int folds,
                     const RandomForestParameters& forest_parameters)
{
  check::folds("pcl_terrain::crf::heldOutProbabilities", folds, tiles.size(), "tiles");
  std::vector<LabelledGrid> labelled(tiles.size());
  for (int fold = 0; fold < folds; ++fold) {
    FeatureMatrix features;
    std::vector<int> labels;
    foldTrainingCells(tiles, folds, fold, features, labels);
    const RandomForest forest = RandomForest::train(features, labels, schema, forest_parameters);
    for (std::size_t t = 0; t < tiles.size(); ++t)
      if (static_cast<int>(t) % folds == fold) {
        labelled[t].graph = tiles[t].graph;
        labelled[t].probabilities = forest.probabilities(tiles[t].features).cast<double>();
        labelled[t].appearance = tiles[t].appearance;
        labelled[t].truth = tiles[t].truth;
      }
  }
  return labelled;
}

std::vector<double>
defaultBetas(PairwiseEnergy energy)
{
  return energy == PairwiseEnergy::contrast ? std::vector<double>{0.5, 2.0, 8.0}
                                            : std::vector<double>{0.25, 0.5, 1.0, 2.0};
}

SpatialModel
learnSpatialModel(const std::vector<CellTile>& tiles,
                  const ModelSchema& schema,
                  SpatialModel model,
                  const SpatialLearningOptions& options)
{
  const int classes = static_cast<int>(schema.class_names.size());
  const std::vector<LabelledGrid> held_out = heldOutProbabilities(tiles, schema, options.folds, options.forest);
  const ParameterSearchResult search =
      searchParameters(held_out, classes, model.energy, options.lambdas,
                       options.betas.empty() ? defaultBetas(model.energy) : options.betas, options.folds, model.annealing);
  model.lambda = search.lambda;
  model.beta = search.beta;
  std::vector<GridGraph> graphs;
  std::vector<std::vector<int>> truth;
  for (const auto& tile : tiles) {
    graphs.push_back(tile.graph);
    truth.push_back(tile.truth);
  }
  model.adjacency = AdjacencyModel::count(graphs, truth, classes);
  return model;
}

} // namespace pcl_terrain::crf
