// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/confusion_matrix.h>
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/parameter_search.h>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace pcl_terrain::crf;

/** Grids split into two regions of random classes, with cell-wise probabilities that are right
 * 60 % of the time, and appearance that differs between the regions. */
std::vector<LabelledGrid>
noisyGrids(int count, int classes, std::mt19937& rng)
{
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, classes - 1);
  std::vector<LabelledGrid> grids;
  for (int g = 0; g < count; ++g) {
    const int rows = 5, cols = 6;
    LabelledGrid grid;
    grid.graph = GridGraph(rows, cols, std::vector<bool>(rows * cols, true));
    const int left = pick(rng), right = (left + 1 + pick(rng) % (classes - 1)) % classes;
    grid.probabilities.resize(rows * cols, classes);
    grid.appearance.resize(rows * cols, 3);
    for (int i = 0; i < rows * cols; ++i) {
      const int truth = i % cols < cols / 2 ? left : right;
      grid.truth.push_back(truth);
      const int shown = uniform(rng) < 0.6 ? truth : pick(rng);
      for (int k = 0; k < classes; ++k)
        grid.probabilities(i, k) = 0.2 * uniform(rng) + (k == shown ? 0.5 : 0.0);
      grid.probabilities.row(i) /= grid.probabilities.row(i).sum();
      grid.appearance.row(i) = Eigen::RowVector3d::Constant(0.1 * truth + 0.02 * uniform(rng));
    }
    grids.push_back(grid);
  }
  return grids;
}

TEST(ConfusionMatrix, ClassificationRateIsTheMeanTruePositiveRate)
{
  pcl_terrain::ConfusionMatrix confusion(3);
  confusion.add({0, 0, 0, 0, 1, 1, pcl_terrain::no_class}, {0, 0, 0, 1, 1, 0, 2});
  EXPECT_DOUBLE_EQ(confusion.truePositiveRate(0), 0.75);
  EXPECT_DOUBLE_EQ(confusion.truePositiveRate(1), 0.5);
  EXPECT_TRUE(std::isnan(confusion.truePositiveRate(2)));
  EXPECT_DOUBLE_EQ(confusion.classificationRate(), 0.625); // class 2 has no sample
  EXPECT_DOUBLE_EQ(confusion.accuracy(), 4.0 / 6.0);
  EXPECT_THROW(confusion.add(0, 3), pcl_terrain::InvalidParameter);
}

TEST(ParameterSearch, PicksTheBestPairAndBeatsTheCellwiseRate)
{
  std::mt19937 rng{42};
  const std::vector<LabelledGrid> grids = noisyGrids(10, 4, rng);
  const std::vector<double> lambdas{0.25, 0.5, 1.0}, betas{0.0, 2.0, 8.0};
  for (const PairwiseEnergy energy : {PairwiseEnergy::contrast, PairwiseEnergy::adjacency}) {
    const ParameterSearchResult result = searchParameters(grids, 4, energy, lambdas, betas, 5);
    EXPECT_EQ(result.rates.rows(), 3);
    EXPECT_EQ(result.rates.cols(), 3);
    EXPECT_DOUBLE_EQ(result.classification_rate, result.rates.maxCoeff());
    EXPECT_NEAR(result.cellwise_classification_rate, 0.7, 0.1); // 60 % shown right, + luck of the others
    EXPECT_GT(result.classification_rate, result.cellwise_classification_rate + 0.1);
  }
}

TEST(ParameterSearch, RejectsBadFoldsAndEmptyCandidates)
{
  std::mt19937 rng{1};
  const std::vector<LabelledGrid> grids = noisyGrids(3, 3, rng);
  EXPECT_THROW(searchParameters(grids, 3, PairwiseEnergy::contrast, {0.5}, {2.0}, 4), pcl_terrain::InvalidParameter);
  EXPECT_THROW(searchParameters(grids, 3, PairwiseEnergy::contrast, {}, {2.0}, 2), pcl_terrain::InvalidParameter);
}

} // namespace
