// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/confusion_matrix.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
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
  std::vector<int> cells;               ///< grid cell per row (-1: not a cell, e.g. a whole image)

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

/** \brief A Markdown table of classification rates: a row per method (its name and confusion
 * matrix), columns the classification rate and each class's true-positive rate, in percent with
 * one decimal (NaN for a class without samples prints as `nan`).
 * \code
 * std::cout << pcl_terrain::ratesMarkdown({{"cell-wise", &cellwise}, {"CRF", &crf}}, classes);
 * \endcode
 * \ingroup classification
 */
std::string
ratesMarkdown(const std::vector<std::pair<std::string, const ConfusionMatrix*>>& rows,
              const std::vector<std::string>& class_names);

/** \brief The classes of two sample sets together, sorted by name (e.g. a LiDAR and a camera
 * set of the same drives, before relabelSamples()). \ingroup classification */
std::vector<std::string>
classUnion(const std::vector<std::string>& a, const std::vector<std::string>& b);

/** \brief Re-indexes the labels of `samples` onto `class_names`, which must contain all of its
 * own classes, and makes them its schema's classes.
 * \throws InvalidParameter naming the first class of the samples that class_names lacks
 * \ingroup classification */
void
relabelSamples(SampleSet& samples, const std::vector<std::string>& class_names);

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

/** \brief What crossValidateFusion() measured on the camera's cells. */
struct FusionEvaluation {
  ConfusionMatrix image_only{1};  ///< the image forest alone
  ConfusionMatrix lidar_only{1};  ///< the LiDAR forest where it sees the cell, else 1/K (ties: class 0)
  ConfusionMatrix fused{1};       ///< fused by fuseCellProbabilities()
  int cells{0};                   ///< camera cells evaluated
  int cells_with_lidar{0};        ///< of those, cells the LiDAR classified too
};

/** \brief Cross-validates LiDAR–camera fusion (§4.5, Tab. 4.4) over whole grids.
 * \details `lidar` and `image` are the LiDAR and camera samples of the same grids: group names
 * name the grid (frame) and `cells` the cell, so that a camera cell finds its LiDAR cell. Folds
 * split the union of grids; per fold one forest per sensor is trained on the other folds, and every
 * camera cell of the held-out grids is classified by the image forest alone, by the LiDAR forest
 * (1/K where it has no sample of the cell) and by the fusion, against the camera cell's label.
 * \param[in] weighted true: weighted sum with weight k (Eq. 4.11); false: normalized maximum (Eq. 4.12)
 * \throws InvalidInput if the two sets have other class lists or lack cells; as crossValidate()
 * \ingroup classification
 */
FusionEvaluation
crossValidateFusion(const SampleSet& lidar,
                    const SampleSet& image,
                    int k,
                    const RandomForestParameters& parameters,
                    bool weighted,
                    float fusion_k,
                    std::uint32_t seed = 42);

} // namespace pcl_terrain
