// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/crf/parameter_search.h>

namespace pcl_terrain::crf {

std::vector<AdjacencyModel>
foldAdjacency(const std::vector<GridGraph>& graphs, const std::vector<std::vector<int>>& truth, int classes, int folds)
{
  std::vector<AdjacencyModel> models;
  for (int fold = 0; fold < folds; ++fold) {
    std::vector<GridGraph> training_graphs;
    std::vector<std::vector<int>> training_truth;
    for (std::size_t g = 0; g < graphs.size(); ++g)
      if (static_cast<int>(g % static_cast<std::size_t>(folds)) != fold) {
        training_graphs.push_back(graphs[g]);
        training_truth.push_back(truth[g]);
      }
    models.push_back(AdjacencyModel::count(training_graphs, training_truth, classes));
  }
  return models;
}

ParameterSearchResult
searchParameters(const std::vector<LabelledGrid>& grids,
                 int classes,
                 PairwiseEnergy energy,
                 const std::vector<double>& lambdas,
                 const std::vector<double>& betas,
                 int folds,
                 const AnnealingParameters& annealing)
{
  constexpr const char* where = "pcl_terrain::crf::searchParameters";
  check::atLeast(where, "number of lambdas", static_cast<int>(lambdas.size()), 1);
  check::atLeast(where, "number of betas", static_cast<int>(betas.size()), 1);
  check::folds(where, folds, grids.size(), "grids");

  const auto foldOf = [folds](std::size_t g) { return g % static_cast<std::size_t>(folds); };
  std::vector<GridGraph> graphs;
  std::vector<std::vector<int>> truth;
  for (const auto& grid : grids) {
    graphs.push_back(grid.graph);
    truth.push_back(grid.truth);
  }
  const std::vector<AdjacencyModel> training_adjacency = foldAdjacency(graphs, truth, classes, folds);

  ParameterSearchResult result;
  result.rates.resize(static_cast<Eigen::Index>(lambdas.size()), static_cast<Eigen::Index>(betas.size()));
  ConfusionMatrix cellwise(classes);
  for (const auto& grid : grids) {
    std::vector<int> most_probable(static_cast<std::size_t>(grid.probabilities.rows()));
    for (Eigen::Index i = 0; i < grid.probabilities.rows(); ++i)
      grid.probabilities.row(i).maxCoeff(&most_probable[static_cast<std::size_t>(i)]);
    cellwise.add(grid.truth, most_probable);
  }
  result.cellwise_classification_rate = cellwise.classificationRate();

  result.classification_rate = -1.0;
  for (std::size_t a = 0; a < lambdas.size(); ++a)
    for (std::size_t b = 0; b < betas.size(); ++b) {
      ConfusionMatrix confusion(classes);
      for (std::size_t g = 0; g < grids.size(); ++g) {
        const LabelledGrid& grid = grids[g];
        const GridCrf crf =
            energy == PairwiseEnergy::contrast
                ? GridCrf::contrast(grid.graph, grid.probabilities, grid.appearance, lambdas[a], betas[b])
                : GridCrf::adjacency(grid.graph, grid.probabilities, training_adjacency[foldOf(g)], lambdas[a], betas[b]);
        confusion.add(grid.truth, anneal(crf, annealing).labels);
      }
      const double rate = confusion.classificationRate();
      result.rates(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = rate;
      if (rate > result.classification_rate) {
        result.classification_rate = rate;
        result.lambda = lambdas[a];
        result.beta = betas[b];
      }
    }
  return result;
}

} // namespace pcl_terrain::crf
