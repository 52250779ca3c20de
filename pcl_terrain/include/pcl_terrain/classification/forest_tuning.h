// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/classification/random_forest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief The grid and the inner cross-validation of tuneForest().
 * \details The defaults (2 × 2 × 2 candidates, 3 folds of 50 trees: 24 trainings of half a forest)
 * keep tuning within a few forest trainings; the candidates span the dissertation's defaults.
 * \ingroup classification
 */
struct ForestTuningOptions {
  /** \brief Candidate features per split; 0 = round(√D) (RandomForestParameters::active_feature_count). */
  std::vector<int> active_feature_counts{0, 8};
  std::vector<int> max_depths{12, 25};       ///< maximum depths (RandomForestParameters::max_depth)
  std::vector<int> min_sample_counts{2, 8};  ///< smallest nodes split (RandomForestParameters::min_sample_count)
  int folds{3};                              ///< folds of the inner cross-validation, over whole groups
  int tree_count{50};                        ///< trees of each candidate's forests (the ranking, not the rate, matters)
  std::uint32_t seed{7};                     ///< of the inner folds (not the outer evaluation's 42)

  /** \brief Throws InvalidParameter naming the first invalid field or value (prefix + name). */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief One candidate of tuneForest() and its inner cross-validated classification rate. */
struct ForestCandidate {
  RandomForestParameters parameters;
  double rate{0.0}; ///< mean per-class true-positive rate (§4.6) over the inner folds
};

/** \brief What tuneForest() chose and how every candidate scored. */
struct ForestTuning {
  RandomForestParameters best;            ///< the best candidate, with the base's tree count and balancing
  std::vector<ForestCandidate> candidates; ///< all, in grid order (active, depth, min samples)
};

/** \brief Chooses the forest's active variable count, maximum depth and minimum node size by
 * k-fold cross-validation over whole groups of the training samples only (beyond the dissertation,
 * which kept OpenCV's defaults, §4.6).
 * \details Every combination of the grid is cross-validated with options.tree_count trees and
 * the base's balancing (forestTrainPredict()); the highest rate wins, ties going to the earlier
 * candidate. Nest it inside an outer evaluation (tunedForestTrainPredict()) so that the test
 * data never choose the parameters.
 * \code
 * const pcl_terrain::ForestTuning tuning = pcl_terrain::tuneForest(training, parameters);
 * const auto forest = pcl_terrain::RandomForest::train(training.values, training.labels, training.schema, tuning.best);
 * \endcode
 * \throws InvalidParameter for invalid options or base parameters
 * \throws InvalidInput for fewer groups than folds (as groupFolds())
 * \ingroup classification
 */
ForestTuning
tuneForest(const SampleSet& training, const RandomForestParameters& base, const ForestTuningOptions& options = ForestTuningOptions());

/** \brief A TrainPredict that tunes on each training fold (tuneForest()) and then trains the
 * chosen forest: a nested cross-validation when passed to crossValidate(). */
TrainPredict
tunedForestTrainPredict(const RandomForestParameters& base, const ForestTuningOptions& options = ForestTuningOptions());

} // namespace pcl_terrain
