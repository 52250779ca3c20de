// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/crf/inference.h>

#include <vector>

namespace pcl_terrain::crf {

/** \brief One terrain grid with its cell-wise classification and ground truth, for learning. */
struct LabelledGrid {
  GridGraph graph{0, 0, {}};
  Eigen::MatrixXd probabilities; ///< M × K cell-wise p(y|x)
  Eigen::MatrixXd appearance;    ///< M × D appearance vectors (Eq. 5.1); may be empty for Eq. 5.2
  std::vector<int> truth;        ///< true label per variable (no_class: not scored)
};

/** \brief Which pairwise energy the CRF uses. */
enum class PairwiseEnergy {
  contrast,  ///< Eq. 5.1
  adjacency  ///< Eq. 5.2
};

/** \brief Result of the grid search over λ and β. */
struct ParameterSearchResult {
  double lambda{0.0};
  double beta{0.0};
  double classification_rate{0.0};          ///< of the best pair, over the held-out folds
  double cellwise_classification_rate{0.0}; ///< Alg. 1 alone on the same cells
  /** \brief rates(a, b): the rate for lambdas[a], betas[b]. */
  Eigen::MatrixXd rates;
};

/** \brief For k-fold cross-validation over grids (grid g in fold g mod k): the adjacency
 * statistics of each fold, counted on the true labels of the other folds' grids.
 * \param[in] graphs the grids' graphs
 * \param[in] truth the grids' true labels
 */
std::vector<AdjacencyModel>
foldAdjacency(const std::vector<GridGraph>& graphs, const std::vector<std::vector<int>>& truth, int classes, int folds);

/** \brief Chooses λ and β by k-fold cross-validation over whole grids (§5.4: "determined using
 * cross-validation").
 * \details For each pair, every fold's grids are refined with simulated annealing; with Eq. 5.2 the
 * adjacency statistics are counted on the other folds' true labels only. The pair with the highest
 * classification rate (mean per-class true-positive rate) over all held-out cells wins; ties go to
 * the earlier pair.
 * \throws InvalidParameter for an empty candidate list, folds < 2 or more folds than grids
 * \ingroup crf
 */
ParameterSearchResult
searchParameters(const std::vector<LabelledGrid>& grids,
                 int classes,
                 PairwiseEnergy energy,
                 const std::vector<double>& lambdas,
                 const std::vector<double>& betas,
                 int folds = 5,
                 const AnnealingParameters& annealing = {});

} // namespace pcl_terrain::crf
