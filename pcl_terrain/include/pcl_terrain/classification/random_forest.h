// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/feature_matrix.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Training parameters of RandomForest (§2.3), defaults as in the dissertation.
 * \ingroup classification
 */
struct RandomForestParameters {
  int tree_count{100};          ///< number of trees T (100, §4.6)
  int max_depth{25};            ///< maximum depth of a tree (root = depth 0)
  int min_sample_count{2};      ///< a node with fewer training samples becomes a leaf
  /** \brief Candidate features per split; 0 (default) = round(√D), §2.3. */
  int active_feature_count{0};
  /** \brief Class-balanced training (beyond the dissertation, whose simulated classes had 2 000
   * samples each): every class weighs the same in the splits' impurity and the leaves' votes,
   * through `RTrees` priors proportional to 1 / (samples of the class). Default false. The rate of
   * §4.6 is a mean over classes, so on imbalanced real data a rare class counts as much as the
   * majority class and balancing trades some accuracy for it. */
  bool balance_classes{false};

  /** \brief Throws InvalidParameter naming the first invalid field (prefix + name). */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief What a RandomForest classifies: the names of its classes and of its features.
 * \details `feature_set` names the extractor (e.g. `lidar`, `ltp k=9`) so that a model is only
 * ever applied to the features it was trained on; feature_names are the columns, in order.
 * \ingroup classification
 */
struct ModelSchema {
  std::string feature_set;
  std::vector<std::string> feature_names;
  std::vector<std::string> class_names;
};

/** \brief A random forest classifier over fixed-length feature vectors (Breiman 2001, §2.3).
 * \details Trained with OpenCV's `cv::ml::RTrees` (bootstrap samples, Gini impurity,
 * √D candidate features per split) and then flattened into one array of nodes per forest, trees
 * in pre-order (nodes(), the model file's form). p(y|x) is the fraction of trees voting for y
 * (Eq. 2.9). Inference gives exactly the votes of `RTrees::getVotes` (tested, NaN included: it goes
 * to the right child as in OpenCV) and is about 20× faster on the FX6 frame's cells
 * (docs/performance.md).
 *
 * For inference, fromNodes() builds a second, compact layout: 8-byte slots (threshold; feature
 * index and child pair in one word) whose two children are adjacent, so one comparison picks the
 * next slot without a branch, and per tree one sink slot per class that every leaf leads to.
 * Batch inference walks the trees one after the other, eight samples in lockstep: one tree's
 * slots stay in cache and the eight descents overlap their memory latency.
 *
 * OpenCV's RTrees seeds its generator with a fixed value, so training is deterministic for given
 * data and parameters.
 * \code
 * pcl_terrain::ModelSchema schema{"lidar", {"h_max", ...}, {"asphalt", "grass"}};
 * const auto forest = pcl_terrain::RandomForest::train(samples, labels, schema);
 * const pcl_terrain::FeatureMatrix p = forest.probabilities(test_samples); // rows sum to 1
 * \endcode
 * \note A feature value of exactly FLT_MAX, which `RTrees` reads as "missing", goes to the right
 * child here like any value above the threshold.
 * \note Thread safety: a trained forest is immutable; its const methods may be called from any
 * number of threads.
 * \ingroup classification
 */
class RandomForest {
public:
  /** \brief One node of the flattened forest as stored (nodes(), the model file).
   * \details Inner node: `feature` >= 0; samples with value <= threshold go to the left child
   * (the next node), the others to node `right` (index into nodes()). Leaf: `feature` = -1 and
   * `right` is the class index voted for. */
  struct Node {
    float threshold;
    std::int32_t feature;
    std::int32_t right;
  };

  /** \brief An empty forest (no trees); train() or fromNodes() make a usable one. */
  RandomForest() = default;

  /** \brief Trains a forest.
   * \param[in] samples one feature vector per row, schema.feature_names.size() columns, finite
   * \param[in] labels class index in [0, K) per row, K = schema.class_names.size()
   * \param[in] schema feature set, feature and class names
   * \param[in] parameters see RandomForestParameters
   * \throws InvalidParameter for invalid parameters
   * \throws InvalidInput for an empty training set, a column count other than the schema's, a
   * label out of range, a non-finite value, fewer than two classes, or a class without samples
   * (the message names the class)
   */
  static RandomForest
  train(const FeatureMatrix& samples,
        const std::vector<int>& labels,
        const ModelSchema& schema,
        const RandomForestParameters& parameters = RandomForestParameters());

  /** \brief A forest from flattened nodes (the model reader's way in).
   * \param[in] tree_offsets T + 1 ascending offsets: tree t is nodes [offsets[t], offsets[t+1])
   * \throws InvalidInput if a node's feature, child or class is out of range or the trees are not
   * in pre-order (so that a corrupt file can never make inference read out of bounds), or if a
   * tree has more than 2^(32 − ⌈log2 featureCount()⌉) − classCount() nodes (the inference
   * layout's index width: 268 million for 11 features, 4 million for 1024)
   */
  static RandomForest
  fromNodes(std::vector<Node> nodes, std::vector<std::int32_t> tree_offsets, ModelSchema schema);

  /** \brief Votes per class of one sample. \param[in] sample featureCount() values
   * \param[out] votes classCount() counts, overwritten */
  void
  votes(const float* sample, int* votes) const;

  /** \brief Vote counts, one row per sample (samples.cols() must be featureCount()).
   * \throws InvalidInput for a column count other than featureCount() */
  Eigen::MatrixXi
  votes(const FeatureMatrix& samples) const;

  /** \brief p(y|x) per sample: votes / treeCount(), rows sum to 1.
   * \throws InvalidInput for a column count other than featureCount() */
  FeatureMatrix
  probabilities(const FeatureMatrix& samples) const;

  /** \brief The most voted class per sample (ties: the lowest class index). */
  std::vector<int>
  predict(const FeatureMatrix& samples) const;

  /** \brief Throws InvalidInput unless this model was trained on exactly these features (set and
   * names, in order); the message names the first difference. */
  void
  requireFeatures(const std::string& feature_set, const std::vector<std::string>& feature_names) const;

  /** \brief The schema (feature set, feature names, class names). */
  const ModelSchema&
  schema() const
  {
    return schema_;
  }
  int
  classCount() const
  {
    return static_cast<int>(schema_.class_names.size());
  }
  int
  featureCount() const
  {
    return static_cast<int>(schema_.feature_names.size());
  }
  int
  treeCount() const
  {
    return tree_offsets_.empty() ? 0 : static_cast<int>(tree_offsets_.size()) - 1;
  }
  /** \brief All nodes, tree after tree. */
  const std::vector<Node>&
  nodes() const
  {
    return nodes_;
  }
  /** \brief treeCount() + 1 offsets into nodes(). */
  const std::vector<std::int32_t>&
  treeOffsets() const
  {
    return tree_offsets_;
  }

private:
  /** Inference layout: per tree, classCount() sinks, the root, then child pairs depth-first. */
  struct Slot {
    float threshold;    // NaN in leaves and sinks, so that every comparison is false
    std::uint32_t word; // (pair << feature_bits_) | feature; the pair's slots are at pair (value >
                        // threshold or NaN) and pair + 1 (value <= threshold); a leaf's pair is the
                        // sink of its class, a sink's pair is itself
  };

  std::uint32_t
  next(const Slot* tree, std::uint32_t at, const float* sample) const;
  std::uint32_t
  descend(const Slot* tree, const float* sample) const;
  void
  countVotes(const FeatureMatrix& samples, int* votes) const;
  void
  requireColumns(const FeatureMatrix& samples, const char* where) const;

  std::vector<Node> nodes_;
  std::vector<std::int32_t> tree_offsets_;
  std::vector<Slot> slots_;
  std::vector<std::size_t> tree_starts_; // first slot of each tree in slots_
  std::uint32_t feature_bits_{0};
  ModelSchema schema_;
};

} // namespace pcl_terrain
