// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The OpenCV baselines of Tab. 4.3 on sets whose best achievable accuracy is known.
#include <error_message.h>

#include <pcl_terrain/classification/baseline_classifiers.h>
#include <pcl_terrain/common/error.h>

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace {

using namespace pcl_terrain;

/** `per_blob` samples around each centre (σ = 0.4) with the centre's class; a third feature is
 * constant, so that standardizing must not divide by its zero spread. */
SampleSet
blobs(const std::vector<Eigen::Vector2f>& centres, const std::vector<int>& classes, int class_count, int per_blob,
      std::uint32_t seed)
{
  std::mt19937 rng{seed};
  std::normal_distribution<float> noise(0.0f, 0.4f);
  SampleSet set;
  set.schema.feature_set = "test";
  set.schema.feature_names = {"a", "b", "constant"};
  for (int k = 0; k < class_count; ++k)
    set.schema.class_names.push_back("class" + std::to_string(k));
  set.values.resize(static_cast<Eigen::Index>(centres.size()) * per_blob, 3);
  set.group_names = {"all"};
  Eigen::Index row = 0;
  for (std::size_t b = 0; b < centres.size(); ++b)
    for (int i = 0; i < per_blob; ++i, ++row) {
      set.values.row(row) << centres[b].x() + noise(rng), centres[b].y() + noise(rng), 1.0f;
      set.labels.push_back(classes[b]);
      set.groups.push_back(0);
      set.cells.push_back(-1);
    }
  return set;
}

double
accuracy(const SampleSet& train, const SampleSet& test, BaselineClassifier kind)
{
  const std::vector<int> predicted = baselineTrainPredict(kind)(train, test.values);
  EXPECT_EQ(predicted.size(), test.labels.size());
  int right = 0;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    right += predicted[i] == test.labels[i];
  return static_cast<double>(right) / static_cast<double>(test.labels.size());
}

TEST(BaselineClassifiers, EverySeparatesThreeDistantBlobs)
{
  // Centres 4 m apart with σ = 0.4: the Bayes error is below 10^-6.
  const std::vector<Eigen::Vector2f> centres{{0, 0}, {4, 0}, {0, 4}};
  const SampleSet train = blobs(centres, {0, 1, 2}, 3, 60, 1), test = blobs(centres, {0, 1, 2}, 3, 30, 2);
  for (const char* name : {"mlp", "logistic", "svm", "tree"})
    EXPECT_GE(accuracy(train, test, baselineClassifier(name)), 0.97) << name;
}

TEST(BaselineClassifiers, OnlyTheTreeLearnsExclusiveOr)
{
  // Class by the sign of x·y: no line does better than 3 blobs of 4 (75 %), a tree of two splits
  // gets all four.
  const std::vector<Eigen::Vector2f> centres{{2, 2}, {-2, -2}, {2, -2}, {-2, 2}};
  const std::vector<int> classes{0, 0, 1, 1};
  const SampleSet train = blobs(centres, classes, 2, 60, 3), test = blobs(centres, classes, 2, 30, 4);
  EXPECT_GE(accuracy(train, test, BaselineClassifier::tree), 0.97);
  EXPECT_LE(accuracy(train, test, BaselineClassifier::logistic), 0.8);
  EXPECT_LE(accuracy(train, test, BaselineClassifier::svm), 0.8);
}

TEST(BaselineClassifiers, AnUnknownNameOrAnEmptyTrainingSetIsAClearError)
{
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidParameter>([] { baselineClassifier("forest"); }),
            "baseline classifier 'forest'; expected mlp, logistic, svm or tree");
  SampleSet empty;
  empty.schema.class_names = {"a", "b"};
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidInput>(
                [&] { baselineTrainPredict(BaselineClassifier::svm)(empty, FeatureMatrix(1, 3)); }),
            "empty training set: no samples");
}

} // namespace
