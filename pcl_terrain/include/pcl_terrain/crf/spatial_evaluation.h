// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/crf/spatial_model.h>

#include <string>
#include <vector>

namespace pcl_terrain::crf {

/** \brief What evaluateSpatial() tries. */
struct SpatialEvaluationOptions {
  int folds{5};
  RandomForestParameters forest;
  std::vector<double> lambdas{0.25, 0.5, 1.0, 2.0};
  std::vector<double> contrast_betas{defaultBetas(PairwiseEnergy::contrast)};
  std::vector<double> adjacency_betas{defaultBetas(PairwiseEnergy::adjacency)};
  std::vector<double> potts_betas{0.05, 0.2, 0.5};
  AnnealingParameters annealing;
};

/** \brief Cell-wise against spatial classification on the same cells (Tab. 5.1, 5.2). */
struct SpatialEvaluation {
  ConfusionMatrix cellwise{1};  ///< the forest alone (Alg. 1 of the CRF)
  ConfusionMatrix contrast{1};  ///< CRF with Eq. 5.1 at the chosen λ, β
  ConfusionMatrix adjacency{1}; ///< CRF with Eq. 5.2 at the chosen λ, β
  ConfusionMatrix mrf_cellwise{1}; ///< the per-class Gaussians alone (Alg. 1 of the MRF)
  ConfusionMatrix mrf{1};       ///< MRF baseline (Eq. 2.44 + 2.49) at the chosen β
  ParameterSearchResult contrast_search;
  ParameterSearchResult adjacency_search;
  double potts_beta{0.0};
};

/** \brief k-fold cross-validation over whole tiles: for each fold a forest (and the MRF's
 * Gaussians) is trained on the other folds' cells and classifies the fold's cells; the CRFs then
 * refine every tile, with λ and β chosen by grid search over the pooled held-out folds as in
 * §5.4 and the adjacency statistics of Eq. 5.2 counted on the training folds.
 * \note Choosing λ, β on the held-out folds themselves is what the dissertation reports; it is
 * slightly optimistic for the CRF rows.
 * \throws InvalidParameter for fewer tiles than folds, inconsistent tiles, or a class that has
 * no training cell in some fold
 * \ingroup crf
 */
SpatialEvaluation
evaluateSpatial(const std::vector<CellTile>& tiles,
                const ModelSchema& schema,
                const SpatialEvaluationOptions& options = {});

/** \brief A trained model on test grids: its forest's labels against its CRF's on the same cells. */
struct SpatialModelTest {
  ConfusionMatrix cellwise{1}; ///< the forest alone
  ConfusionMatrix spatial{1};  ///< after the model's CRF (§5.3)
};

/** \brief Classifies every test grid with a trained model's forest and then its CRF
 * (classifySpatially()), and counts both against the grids' truth.
 * \code
 * const crf::SpatialModelTest test = crf::testSpatialModel(*model.spatial, model.forest, grids);
 * std::cout << test.cellwise.classificationRate() << " -> " << test.spatial.classificationRate();
 * \endcode
 * \param[in] model the model's spatial part (learnSpatialModel())
 * \param[in] forest the model's forest, of the classes the grids' truth indexes
 * \param[in] grids whole test grids (tilesFromSamples() with tile_cells 0)
 * \throws InvalidParameter for a grid whose features do not match the forest or its variables
 * \ingroup crf
 */
SpatialModelTest
testSpatialModel(const SpatialModel& model, const RandomForest& forest, const std::vector<CellTile>& grids);

} // namespace pcl_terrain::crf
