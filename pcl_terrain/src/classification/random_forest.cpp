// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/classification/opencv_forest.h>
#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>


#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <new>

namespace pcl_terrain {

void
RandomForestParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::RandomForestParameters";
  check::atLeast(where, prefix + "tree_count", tree_count, 1);
  check::inRange(where, prefix + "max_depth", max_depth, 1, 64);
  check::atLeast(where, prefix + "min_sample_count", min_sample_count, 1);
  check::atLeast(where, prefix + "active_feature_count", active_feature_count, 0);
}

namespace {

void
validateTrainingSet(const FeatureMatrix& samples, const std::vector<int>& labels, const ModelSchema& schema)
{
  const int classes = static_cast<int>(schema.class_names.size());
  if (samples.rows() == 0)
    PCL_TERRAIN_THROW(InvalidInput, "empty training set: no samples");
  if (samples.cols() != static_cast<Eigen::Index>(schema.feature_names.size()))
    PCL_TERRAIN_THROW(InvalidInput, "training samples have " << samples.cols() << " features; the schema names "
                                                             << schema.feature_names.size());
  if (static_cast<Eigen::Index>(labels.size()) != samples.rows())
    PCL_TERRAIN_THROW(InvalidInput, labels.size() << " labels for " << samples.rows() << " training samples");
  if (classes < 2)
    PCL_TERRAIN_THROW(InvalidInput, "a classifier needs at least two classes; the schema has " << classes);
  if (!samples.allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "training samples contain a non-finite value");
  std::vector<int> counts(static_cast<std::size_t>(classes), 0);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= classes)
      PCL_TERRAIN_THROW(InvalidInput, "training label " << labels[i] << " of sample " << i << " is out of range; expected [0, "
                                                        << classes << ")");
    ++counts[static_cast<std::size_t>(labels[i])];
  }
  for (int k = 0; k < classes; ++k)
    if (counts[static_cast<std::size_t>(k)] == 0)
      PCL_TERRAIN_THROW(InvalidInput, "class '" << schema.class_names[static_cast<std::size_t>(k)]
                                                << "' has no training samples; remove it from the class list or add samples");
}

} // namespace

cv::Ptr<cv::ml::RTrees>
trainOpenCvForest(const FeatureMatrix& samples,
                  const std::vector<int>& labels,
                  const ModelSchema& schema,
                  const RandomForestParameters& parameters)
{
  parameters.validate();
  validateTrainingSet(samples, labels, schema);
  cv::Mat data(static_cast<int>(samples.rows()), static_cast<int>(samples.cols()), CV_32F);
  for (int r = 0; r < data.rows; ++r)
    std::copy(samples.row(r).data(), samples.row(r).data() + data.cols, data.ptr<float>(r));
  cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32S);
  std::copy(labels.begin(), labels.end(), responses.ptr<int>(0));
  cv::Mat var_type(1, data.cols + 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<std::uint8_t>(0, data.cols) = cv::ml::VAR_CATEGORICAL;
  const auto train_data = cv::ml::TrainData::create(data, cv::ml::ROW_SAMPLE, responses, cv::noArray(), cv::noArray(),
                                                    cv::noArray(), var_type);

  const int active = parameters.active_feature_count > 0
                         ? std::min(parameters.active_feature_count, data.cols)
                         : std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(data.cols)))));
  auto trees = cv::ml::RTrees::create();
  trees->setMaxDepth(parameters.max_depth);
  trees->setMinSampleCount(parameters.min_sample_count);
  trees->setRegressionAccuracy(0.0f);
  trees->setUseSurrogates(false);
  trees->setMaxCategories(16);
  trees->setCVFolds(0);
  trees->setUse1SERule(false);
  trees->setTruncatePrunedTree(false);
  trees->setCalculateVarImportance(false);
  trees->setActiveVarCount(active);
  trees->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, parameters.tree_count, 0.0));
  if (parameters.balance_classes) {
    // OpenCV multiplies each sample's weight by its class's prior: 1 / count gives every class the
    // same total weight.
    cv::Mat priors(1, static_cast<int>(schema.class_names.size()), CV_32F, cv::Scalar(0.0f));
    for (const int label : labels)
      priors.at<float>(0, label) += 1.0f;
    for (int k = 0; k < priors.cols; ++k)
      priors.at<float>(0, k) = 1.0f / priors.at<float>(0, k);
    trees->setPriors(priors);
  }
  bool trained = false;
  try {
    trained = trees->train(train_data);
  }
  catch (const std::bad_alloc&) {
    // OpenCV reserves 2^max_depth nodes and splits per tree up front, about 100 bytes each:
    // 3.4 GB of address space at the default depth 25, whatever the data.
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::RandomForest::train] max_depth = "
                          << parameters.max_depth << ": OpenCV's RTrees reserves about "
                          << 100.0 * std::ldexp(1.0, parameters.max_depth) / 1e9
                          << " GB of address space for a tree of that depth and the allocation failed; expected a "
                             "smaller max_depth (20 reserves 0.1 GB) or a larger address-space limit (ulimit -v)");
  }
  if (!trained)
    PCL_TERRAIN_THROW(InvalidInput, "OpenCV RTrees training failed on " << samples.rows() << " samples");
  return trees;
}

RandomForest
flattenOpenCvForest(const cv::ml::RTrees& trees, const ModelSchema& schema)
{
  if (!trees.isTrained() || !trees.isClassifier())
    PCL_TERRAIN_THROW(InvalidInput, "flattenOpenCvForest: the RTrees model is not a trained classifier");
  if (trees.getVarCount() != static_cast<int>(schema.feature_names.size()))
    PCL_TERRAIN_THROW(InvalidInput, "flattenOpenCvForest: the RTrees model has " << trees.getVarCount()
                                                                                 << " variables; the schema names "
                                                                                 << schema.feature_names.size());
  const std::vector<int>& roots = trees.getRoots();
  const std::vector<cv::ml::DTrees::Node>& cv_nodes = trees.getNodes();
  const std::vector<cv::ml::DTrees::Split>& cv_splits = trees.getSplits();
  const int classes = static_cast<int>(schema.class_names.size());
  // OpenCV fills subsets only for categorical variables (subsetOfs is not reset for ordered ones).
  const bool has_subsets = !trees.getSubsets().empty();

  std::vector<RandomForest::Node> nodes;
  std::vector<std::int32_t> offsets{0};
  nodes.reserve(cv_nodes.size());
  // Pre-order copy: left subtree right after its parent, the right child's index patched in.
  const std::function<void(int)> copy = [&](int index) {
    const cv::ml::DTrees::Node& node = cv_nodes[static_cast<std::size_t>(index)];
    const std::size_t at = nodes.size();
    if (node.split < 0) {
      const int label = static_cast<int>(std::lround(node.value));
      if (label < 0 || label >= classes)
        PCL_TERRAIN_THROW(InvalidInput, "flattenOpenCvForest: leaf votes for class " << label << "; the schema has "
                                                                                     << classes << " classes");
      nodes.push_back({0.0f, -1, label});
      return;
    }
    const cv::ml::DTrees::Split& split = cv_splits[static_cast<std::size_t>(node.split)];
    if (has_subsets)
      PCL_TERRAIN_THROW(InvalidInput, "flattenOpenCvForest: categorical splits are not supported");
    // OpenCV goes left for value <= c, and the other way round for an inversed split.
    const int first = split.inversed ? node.right : node.left;
    const int second = split.inversed ? node.left : node.right;
    nodes.push_back({split.c, split.varIdx, 0});
    copy(first);
    nodes[at].right = static_cast<std::int32_t>(nodes.size());
    copy(second);
  };
  for (const int root : roots) {
    copy(root);
    offsets.push_back(static_cast<std::int32_t>(nodes.size()));
  }
  return RandomForest::fromNodes(std::move(nodes), std::move(offsets), schema);
}

RandomForest
RandomForest::train(const FeatureMatrix& samples,
                    const std::vector<int>& labels,
                    const ModelSchema& schema,
                    const RandomForestParameters& parameters)
{
  const auto trees = trainOpenCvForest(samples, labels, schema, parameters);
  return flattenOpenCvForest(*trees, schema);
}

RandomForest
RandomForest::fromNodes(std::vector<Node> nodes, std::vector<std::int32_t> tree_offsets, ModelSchema schema)
{
  const auto features = static_cast<std::int32_t>(schema.feature_names.size());
  const auto classes = static_cast<std::int32_t>(schema.class_names.size());
  if (classes < 2)
    PCL_TERRAIN_THROW(InvalidInput, "forest: " << classes << " classes; expected at least 2");
  if (features < 1)
    PCL_TERRAIN_THROW(InvalidInput, "forest: no features");
  if (tree_offsets.size() < 2 || tree_offsets.front() != 0 ||
      tree_offsets.back() != static_cast<std::int32_t>(nodes.size()))
    PCL_TERRAIN_THROW(InvalidInput, "forest: tree offsets do not cover the " << nodes.size() << " nodes");
  RandomForest forest;
  while ((std::int64_t{1} << forest.feature_bits_) < features)
    ++forest.feature_bits_;
  const std::int64_t max_slots = std::int64_t{1} << (32 - forest.feature_bits_);
  const std::uint32_t bits = forest.feature_bits_;
  constexpr float leaf_threshold = std::numeric_limits<float>::quiet_NaN();
  std::vector<Slot>& slots = forest.slots_;
  slots.reserve(nodes.size() + (tree_offsets.size() - 1) * static_cast<std::size_t>(classes));
  for (std::size_t t = 0; t + 1 < tree_offsets.size(); ++t) {
    const std::int32_t first = tree_offsets[t], last = tree_offsets[t + 1];
    if (last <= first)
      PCL_TERRAIN_THROW(InvalidInput, "forest: tree " << t << " is empty");
    if (last > static_cast<std::int32_t>(nodes.size()))
      PCL_TERRAIN_THROW(InvalidInput, "forest: tree " << t << " ends at node " << last << "; expected at most the "
                                                      << nodes.size() << " nodes");
    if (classes + std::int64_t{last - first} > max_slots)
      PCL_TERRAIN_THROW(InvalidInput, "forest: tree " << t << " has " << last - first << " nodes; with " << features
                                                      << " features inference holds at most " << max_slots - classes
                                                      << " per tree");
    const std::size_t start = slots.size();
    forest.tree_starts_.push_back(start);
    for (std::int32_t k = 0; k < classes; ++k)
      slots.push_back({leaf_threshold, static_cast<std::uint32_t>(k) << bits});
    slots.emplace_back(); // the root, at local slot `classes`
    // A valid pre-order tree: every inner node's right child lies after its left subtree and
    // inside the tree; walking it visits every node exactly once. The walk also lays out the
    // slots, each child pair right after its parent's, the left subtree first.
    std::vector<std::pair<std::int32_t, std::uint32_t>> stack{{first, static_cast<std::uint32_t>(classes)}}; // node, slot
    std::int32_t expected = first;
    while (!stack.empty()) {
      const auto [i, slot] = stack.back();
      stack.pop_back();
      if (i != expected)
        PCL_TERRAIN_THROW(InvalidInput, "forest: tree " << t << " is not in pre-order at node " << i);
      ++expected;
      const Node& node = nodes[static_cast<std::size_t>(i)];
      if (node.feature < -1)
        PCL_TERRAIN_THROW(InvalidInput, "forest: node " << i << " of tree " << t << " has feature index " << node.feature
                                                        << "; expected -1 (a leaf) or a feature in [0, " << features << ")");
      if (node.feature == -1) {
        if (node.right < 0 || node.right >= classes)
          PCL_TERRAIN_THROW(InvalidInput, "forest: leaf " << i << " of tree " << t << " votes for class " << node.right
                                                          << "; expected [0, " << classes << ")");
        slots[start + slot] = {leaf_threshold, static_cast<std::uint32_t>(node.right) << bits}; // on to its sink
        continue;
      }
      if (node.feature >= features || !std::isfinite(node.threshold))
        PCL_TERRAIN_THROW(InvalidInput, "forest: node " << i << " of tree " << t << " splits on feature " << node.feature
                                                        << " at " << node.threshold << "; expected a feature in [0, "
                                                        << features << ") and a finite threshold");
      if (node.right <= i + 1 || node.right >= last)
        PCL_TERRAIN_THROW(InvalidInput, "forest: node " << i << " of tree " << t << " has right child " << node.right
                                                        << "; expected in (" << i + 1 << ", " << last << ")");
      const auto pair = static_cast<std::uint32_t>(slots.size() - start);
      slots[start + slot] = {node.threshold, (pair << bits) | static_cast<std::uint32_t>(node.feature)};
      slots.resize(slots.size() + 2);
      stack.emplace_back(node.right, pair);
      stack.emplace_back(i + 1, pair + 1);
    }
    if (expected != last)
      PCL_TERRAIN_THROW(InvalidInput, "forest: tree " << t << " reaches " << expected - first << " of its "
                                                      << last - first << " nodes");
  }
  forest.nodes_ = std::move(nodes);
  forest.tree_offsets_ = std::move(tree_offsets);
  forest.schema_ = std::move(schema);
  return forest;
}

inline std::uint32_t
RandomForest::next(const Slot* tree, std::uint32_t at, const float* sample) const
{
  const Slot slot = tree[at];
  const std::uint32_t feature = slot.word & ((std::uint32_t{1} << feature_bits_) - 1);
  return (slot.word >> feature_bits_) + static_cast<std::uint32_t>(sample[feature] <= slot.threshold);
}

inline std::uint32_t
RandomForest::descend(const Slot* tree, const float* sample) const
{
  const auto sinks = static_cast<std::uint32_t>(classCount());
  std::uint32_t at = sinks; // the root
  while (at >= sinks)
    at = next(tree, at, sample);
  return at; // the sink's index is the class
}

void
RandomForest::votes(const float* sample, int* votes) const
{
  std::fill(votes, votes + classCount(), 0);
  for (const std::size_t start : tree_starts_)
    ++votes[descend(slots_.data() + start, sample)];
}

void
RandomForest::requireColumns(const FeatureMatrix& samples, const char* where) const
{
  if (treeCount() == 0)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::RandomForest::" << where << "] the forest is empty (not trained)");
  if (samples.cols() != featureCount())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::RandomForest::" << where << "] samples have " << samples.cols()
                                                                   << " features; the model (" << schema_.feature_set
                                                                   << ") expects " << featureCount());
}

void
RandomForest::countVotes(const FeatureMatrix& samples, int* votes) const
{
  // Tree by tree, so that one tree's slots stay in cache while every sample descends it, and
  // eight samples at a time, so that their loads overlap. A sink sends every value to itself, so
  // lanes that arrive early wait without a branch until all eight sit on a sink.
  const auto rows = static_cast<std::size_t>(samples.rows());
  const auto columns = static_cast<std::size_t>(samples.cols());
  const auto classes = static_cast<std::uint32_t>(classCount());
  std::fill(votes, votes + rows * classes, 0);
  constexpr std::size_t lanes = 8;
  // Checked every fourth level: at most three idle steps on a sink (an L1 hit) per lane, instead
  // of a reduction over the lanes after every level.
  constexpr int levels_per_check = 4;
  const float* data = samples.data();
  for (const std::size_t start : tree_starts_) {
    const Slot* tree = slots_.data() + start;
    std::size_t i = 0;
    for (; i + lanes <= rows; i += lanes) {
      const float* sample[lanes];
      std::uint32_t at[lanes];
      for (std::size_t l = 0; l < lanes; ++l) {
        sample[l] = data + (i + l) * columns;
        at[l] = classes; // the root
      }
      bool arrived;
      do {
        for (int level = 0; level < levels_per_check; ++level)
          for (std::size_t l = 0; l < lanes; ++l)
            at[l] = next(tree, at[l], sample[l]);
        arrived = *std::max_element(at, at + lanes) < classes; // every lane on a sink
      } while (!arrived);
      for (std::size_t l = 0; l < lanes; ++l)
        ++votes[(i + l) * classes + at[l]];
    }
    for (; i < rows; ++i)
      ++votes[i * classes + descend(tree, data + i * columns)];
  }
}

Eigen::MatrixXi
RandomForest::votes(const FeatureMatrix& samples) const
{
  requireColumns(samples, "votes");
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> result(samples.rows(), classCount());
  countVotes(samples, result.data());
  return result;
}

FeatureMatrix
RandomForest::probabilities(const FeatureMatrix& samples) const
{
  requireColumns(samples, "probabilities");
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> counts(samples.rows(), classCount());
  countVotes(samples, counts.data());
  return counts.cast<float>() * (1.0f / static_cast<float>(treeCount()));
}

std::vector<int>
RandomForest::predict(const FeatureMatrix& samples) const
{
  requireColumns(samples, "predict");
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> counts(samples.rows(), classCount());
  countVotes(samples, counts.data());
  std::vector<int> result(static_cast<std::size_t>(samples.rows()));
  for (Eigen::Index i = 0; i < samples.rows(); ++i) {
    Eigen::Index best = 0;
    counts.row(i).maxCoeff(&best); // first maximum: ties go to the lowest class index
    result[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return result;
}

void
RandomForest::requireFeatures(const std::string& feature_set, const std::vector<std::string>& feature_names) const
{
  if (feature_set != schema_.feature_set)
    PCL_TERRAIN_THROW(InvalidInput, "the model was trained on feature set '" << schema_.feature_set << "', not '"
                                                                             << feature_set << "'");
  if (feature_names.size() != schema_.feature_names.size())
    PCL_TERRAIN_THROW(InvalidInput, "the model expects " << schema_.feature_names.size() << " features ("
                                                         << schema_.feature_set << "); the data have "
                                                         << feature_names.size());
  for (std::size_t i = 0; i < feature_names.size(); ++i)
    if (feature_names[i] != schema_.feature_names[i])
      PCL_TERRAIN_THROW(InvalidInput, "feature " << i << " is '" << feature_names[i] << "'; the model expects '"
                                                 << schema_.feature_names[i] << "'");
}

} // namespace pcl_terrain
