// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/confusion_matrix.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Labelled feature vectors with the group (grid, image, spatial tile) each came from.
 * \details Cross-validation splits whole groups, never the samples of one group (§4.6): the
 * cells of one grid, which share pixels (TSURF) or points, stay together.
 * \ingroup classification
 */
struct SampleSet {
  ModelSchema schema;                   ///< feature set, feature names, class names
  FeatureMatrix values;                 ///< one row per sample
  std::vector<int> labels;              ///< class index per row
  std::vector<int> groups;              ///< group index per row
  std::vector<std::string> group_names; ///< name per group index

  /** \brief Number of samples. */
  int
  size() const
  {
    return static_cast<int>(labels.size());
  }
  /** \brief The rows `rows` of this set (same schema and groups). */
  SampleSet
  subset(const std::vector<int>& rows) const;
};

/** \brief A confusion matrix (common/confusion_matrix.h) as a Markdown table: counts, per-class
 * true-positive rates and the classification rate of §4.6 (mean per-class true-positive rate).
 * \ingroup classification
 */
std::string
confusionMarkdown(const ConfusionMatrix& confusion, const std::vector<std::string>& class_names);

/** \brief Assigns each of `group_count` groups to one of k folds: a seeded random permutation of
 * the groups dealt round-robin, so fold sizes in groups differ by at most one.
 * \throws InvalidParameter for k < 2; InvalidInput for fewer groups than folds
 * \ingroup classification
 */
std::vector<int>
groupFolds(int group_count, int k, std::uint32_t seed = 42);

/** \brief Trains on the samples at `train`, predicts those at `test`, returns a class per test row. */
using TrainPredict = std::function<std::vector<int>(const SampleSet& train, const FeatureMatrix& test)>;

/** \brief k-fold cross-validation over whole groups (§4.6).
 * \details Each fold is predicted by a model trained on the other folds; the confusion matrix
 * sums all folds. A class may miss from a training fold's data; train_predict then sees a set
 * whose class has no samples, so pass a function that handles that (the forest refuses: see
 * crossValidateForest()).
 * \throws as groupFolds() and train_predict
 * \ingroup classification
 */
ConfusionMatrix
crossValidate(const SampleSet& samples, int k, const TrainPredict& train_predict, std::uint32_t seed = 42);

/** \brief A TrainPredict of a RandomForest, which trains on the classes present in the training
 * fold only (a class absent from it is never predicted). */
TrainPredict
forestTrainPredict(const RandomForestParameters& parameters);

} // namespace pcl_terrain
