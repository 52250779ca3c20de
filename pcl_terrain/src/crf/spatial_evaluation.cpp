// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/crf/spatial_evaluation.h>

namespace pcl_terrain::crf {

SpatialEvaluation
evaluateSpatial(const std::vector<CellTile>& tiles, const ModelSchema& schema, const SpatialEvaluationOptions& options)
{
  constexpr const char* where = "pcl_terrain::crf::evaluateSpatial";
  const int classes = static_cast<int>(schema.class_names.size());
  check::folds(where, options.folds, tiles.size(), "tiles");
  for (const auto& tile : tiles)
    if (tile.features.rows() != tile.graph.size() || tile.appearance.rows() != tile.graph.size() ||
        tile.truth.size() != static_cast<std::size_t>(tile.graph.size()) ||
        tile.features.cols() != static_cast<Eigen::Index>(schema.feature_names.size()))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] a tile's features, appearance and truth do not match its "
                                              << tile.graph.size() << " variables and "
                                              << schema.feature_names.size() << " features");

  SpatialEvaluation result;
  result.cellwise = result.contrast = result.adjacency = result.mrf_cellwise = result.mrf = ConfusionMatrix(classes);

  // Held-out forest probabilities and Gaussian MRFs, fold by fold.
  const std::vector<LabelledGrid> labelled = heldOutProbabilities(tiles, schema, options.folds, options.forest);
  std::vector<GaussianClassModel> gaussians;
  for (int fold = 0; fold < options.folds; ++fold) {
    FeatureMatrix features;
    std::vector<int> labels;
    foldTrainingCells(tiles, options.folds, fold, features, labels);
    gaussians.push_back(GaussianClassModel::fit(features.cast<double>(), labels, classes));
  }

  result.contrast_search = searchParameters(labelled, classes, PairwiseEnergy::contrast, options.lambdas,
                                            options.contrast_betas, options.folds, options.annealing);
  result.adjacency_search = searchParameters(labelled, classes, PairwiseEnergy::adjacency, options.lambdas,
                                             options.adjacency_betas, options.folds, options.annealing);

  // The rows of the table at the chosen parameters, with their confusion matrices.
  std::vector<GridGraph> graphs;
  std::vector<std::vector<int>> truth;
  for (const auto& tile : tiles) {
    graphs.push_back(tile.graph);
    truth.push_back(tile.truth);
  }
  const std::vector<AdjacencyModel> adjacency = foldAdjacency(graphs, truth, classes, options.folds);
  double best_potts_rate = -1.0;
  for (const double beta : options.potts_betas) {
    ConfusionMatrix mrf(classes), mrf_cellwise(classes);
    for (std::size_t t = 0; t < tiles.size(); ++t) {
      const GridCrf potts = GridCrf::potts(tiles[t].graph, tiles[t].features.cast<double>(),
                                           gaussians[t % static_cast<std::size_t>(options.folds)], beta);
      mrf_cellwise.add(tiles[t].truth, initialLabels(potts));
      mrf.add(tiles[t].truth, anneal(potts, options.annealing).labels);
    }
    if (mrf.classificationRate() > best_potts_rate) {
      best_potts_rate = mrf.classificationRate();
      result.mrf = mrf;
      result.mrf_cellwise = mrf_cellwise;
      result.potts_beta = beta;
    }
  }
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const LabelledGrid& grid = labelled[t];
    result.cellwise.add(grid.truth, initialLabels(GridCrf::contrast(grid.graph, grid.probabilities, grid.appearance,
                                                                    1.0, 0.0)));
    result.contrast.add(grid.truth,
                        anneal(GridCrf::contrast(grid.graph, grid.probabilities, grid.appearance,
                                                 result.contrast_search.lambda, result.contrast_search.beta),
                               options.annealing)
                            .labels);
    result.adjacency.add(grid.truth,
                         anneal(GridCrf::adjacency(grid.graph, grid.probabilities,
                                                   adjacency[t % static_cast<std::size_t>(options.folds)],
                                                   result.adjacency_search.lambda, result.adjacency_search.beta),
                                options.annealing)
                             .labels);
  }
  return result;
}

SpatialModelTest
testSpatialModel(const SpatialModel& model, const RandomForest& forest, const std::vector<CellTile>& grids)
{
  const int classes = static_cast<int>(forest.schema().class_names.size());
  SpatialModelTest result{ConfusionMatrix(classes), ConfusionMatrix(classes)};
  for (const auto& grid : grids) {
    if (grid.features.rows() != grid.graph.size() || grid.truth.size() != static_cast<std::size_t>(grid.graph.size()))
      PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::crf::testSpatialModel] grid '"
                                              << grid.group << "': " << grid.features.rows() << " feature rows and "
                                              << grid.truth.size() << " true labels for " << grid.graph.size()
                                              << " variables; expected one each");
    const SpatialClassification classified =
        classifySpatially(model, grid.graph, forest.probabilities(grid.features).cast<double>(), grid.appearance);
    result.cellwise.add(grid.truth, classified.cellwise);
    result.spatial.add(grid.truth, classified.inference.labels);
  }
  return result;
}

} // namespace pcl_terrain::crf
