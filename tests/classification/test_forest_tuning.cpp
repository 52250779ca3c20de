// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/classification/forest_tuning.h>
#include <pcl_terrain/classification/random_forest.h>
#include <pcl_terrain/common/confusion_matrix.h>

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace {

using pcl_terrain::FeatureMatrix;
using pcl_terrain::ForestTuningOptions;
using pcl_terrain::InvalidParameter;
using pcl_terrain::RandomForest;
using pcl_terrain::RandomForestParameters;
using pcl_terrain::SampleSet;
using pcl_terrain_test::errorMessage;

/** Two overlapping 2-D Gaussian classes, means (0, 0) and (1.2, 1.2), unit deviation:
 * `majority` samples of class 0 and `minority` of class 1, one group per 10 samples. */
SampleSet
twoGaussians(int majority, int minority, std::uint32_t seed)
{
  std::mt19937 rng{seed};
  std::normal_distribution<float> noise(0.0f, 1.0f);
  SampleSet set;
  set.schema = {"toy", {"a", "b"}, {"common", "rare"}};
  set.values.resize(majority + minority, 2);
  for (int i = 0; i < majority + minority; ++i) {
    const int label = i < majority ? 0 : 1;
    const float mean = label == 0 ? 0.0f : 1.2f;
    set.values(i, 0) = mean + noise(rng);
    set.values(i, 1) = mean + noise(rng);
    set.labels.push_back(label);
    set.groups.push_back(i / 10);
    set.cells.push_back(-1);
  }
  for (int g = 0; g <= (majority + minority - 1) / 10; ++g)
    set.group_names.push_back("g" + std::to_string(g));
  return set;
}

/** Per-class true-positive rates of a forest on a test set. */
pcl_terrain::ConfusionMatrix
confusionOf(const RandomForest& forest, const SampleSet& test)
{
  pcl_terrain::ConfusionMatrix confusion(2);
  confusion.add(test.labels, forest.predict(test.values));
  return confusion;
}

TEST(RandomForest, BalancedTrainingRaisesTheMinorityClassRate)
{
  const SampleSet train = twoGaussians(1000, 50, 1);
  const SampleSet test = twoGaussians(500, 500, 2); // balanced, so both rates are measured alike
  RandomForestParameters plain;
  plain.tree_count = 50;
  plain.min_sample_count = 20; // leaves of mixed classes, where the weights decide the vote
  RandomForestParameters balanced = plain;
  balanced.balance_classes = true;
  const auto confusion_plain = confusionOf(RandomForest::train(train.values, train.labels, train.schema, plain), test);
  const auto confusion_balanced =
      confusionOf(RandomForest::train(train.values, train.labels, train.schema, balanced), test);
  // Unweighted, the 20:1 prior makes "common" win almost everywhere in the overlap.
  EXPECT_LT(confusion_plain.truePositiveRate(1), 0.35);
  EXPECT_GT(confusion_balanced.truePositiveRate(1), confusion_plain.truePositiveRate(1) + 0.25);
  EXPECT_GT(confusion_balanced.classificationRate(), confusion_plain.classificationRate());
}

TEST(TuneForest, PicksTheDepthThatCanLearnExclusiveOr)
{
  // XOR of the signs of two features: a tree of depth 1 cannot separate it, depth 6 can.
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  SampleSet set;
  set.schema = {"toy", {"a", "b"}, {"same", "different"}};
  set.values.resize(400, 2);
  for (int i = 0; i < 400; ++i) {
    set.values(i, 0) = uniform(rng);
    set.values(i, 1) = uniform(rng);
    set.labels.push_back((set.values(i, 0) > 0.0f) != (set.values(i, 1) > 0.0f) ? 1 : 0);
    set.groups.push_back(i / 20);
    set.cells.push_back(-1);
  }
  for (int g = 0; g < 20; ++g)
    set.group_names.push_back("g" + std::to_string(g));
  ForestTuningOptions options;
  options.active_feature_counts = {2};
  options.max_depths = {1, 6};
  options.min_sample_counts = {2};
  options.tree_count = 20;
  RandomForestParameters base;
  base.tree_count = 30;
  base.balance_classes = true;
  const pcl_terrain::ForestTuning tuning = pcl_terrain::tuneForest(set, base, options);
  ASSERT_EQ(tuning.candidates.size(), 2u);
  EXPECT_EQ(tuning.candidates[0].parameters.max_depth, 1);
  EXPECT_LT(tuning.candidates[0].rate, 0.75);
  EXPECT_GT(tuning.candidates[1].rate, 0.9);
  EXPECT_EQ(tuning.best.max_depth, 6);
  EXPECT_EQ(tuning.best.active_feature_count, 2);
  // The base's tree count and balancing are kept; only the grid's parameters change.
  EXPECT_EQ(tuning.best.tree_count, 30);
  EXPECT_TRUE(tuning.best.balance_classes);
  // Nested in an outer cross-validation, the tuned forest learns the XOR as well.
  const auto nested = pcl_terrain::crossValidate(set, 4, pcl_terrain::tunedForestTrainPredict(base, options));
  EXPECT_GT(nested.classificationRate(), 0.9);
}

TEST(ForestTuningOptions, InvalidGridsAreRefusedNamingTheField)
{
  const SampleSet set = twoGaussians(40, 40, 3);
  const auto message = [&](const ForestTuningOptions& options) {
    return errorMessage<InvalidParameter>([&] { pcl_terrain::tuneForest(set, RandomForestParameters(), options); });
  };
  ForestTuningOptions empty;
  empty.max_depths.clear();
  EXPECT_NE(message(empty).find("[pcl_terrain::ForestTuningOptions] max_depths is empty; expected at least one candidate"),
            std::string::npos);
  ForestTuningOptions deep;
  deep.max_depths = {10, 65};
  EXPECT_NE(message(deep).find("max_depths[] = 65; expected in [1, 64]"), std::string::npos);
  ForestTuningOptions negative;
  negative.active_feature_counts = {-1};
  EXPECT_NE(message(negative).find("active_feature_counts[] = -1; expected >= 0"), std::string::npos);
  ForestTuningOptions zero;
  zero.min_sample_counts = {0};
  EXPECT_NE(message(zero).find("min_sample_counts[] = 0; expected >= 1"), std::string::npos);
  ForestTuningOptions one_fold;
  one_fold.folds = 1;
  EXPECT_NE(message(one_fold).find("folds = 1; expected >= 2"), std::string::npos);
  ForestTuningOptions no_trees;
  no_trees.tree_count = 0;
  EXPECT_NE(message(no_trees).find("tree_count = 0; expected >= 1"), std::string::npos);
  RandomForestParameters bad_base;
  bad_base.tree_count = 0;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { pcl_terrain::tuneForest(set, bad_base); }).find("tree_count = 0"),
            std::string::npos);
}

TEST(TuneForest, FewerGroupsThanFoldsIsInvalidInput)
{
  SampleSet set = twoGaussians(10, 10, 4); // two groups
  const std::string message =
      errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::tuneForest(set, RandomForestParameters()); });
  EXPECT_NE(message.find("3-fold cross-validation needs at least 3 groups (grids, images or tiles); the data have 2"),
            std::string::npos)
      << message;
}

} // namespace
