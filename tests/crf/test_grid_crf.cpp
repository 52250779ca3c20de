// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/crf/grid_crf.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using pcl_terrain::crf::AdjacencyModel;
using pcl_terrain::crf::GaussianClassModel;
using pcl_terrain::crf::GridCrf;
using pcl_terrain::crf::GridGraph;
using pcl_terrain::crf::Neighbourhood;

GridGraph
fullGrid(int rows, int cols, Neighbourhood neighbourhood = Neighbourhood::eight)
{
  return GridGraph(rows, cols, std::vector<bool>(static_cast<std::size_t>(rows * cols), true), neighbourhood);
}

AdjacencyModel
twoClassAdjacency()
{
  AdjacencyModel model;
  model.conditional.resize(2, 2);
  model.conditional << 0.8, 0.2, 0.3, 0.7;
  model.prior.resize(2);
  model.prior << 0.6, 0.4;
  return model;
}

TEST(GridGraph, NeighboursOfAThreeByThreeGrid)
{
  const GridGraph eight = fullGrid(3, 3);
  EXPECT_EQ(eight.degree(4), 8); // the centre
  EXPECT_EQ(eight.degree(0), 3); // a corner
  EXPECT_EQ(eight.degree(1), 5); // an edge cell
  EXPECT_EQ(eight.arcCount(), 2 * 20);
  const GridGraph four = fullGrid(3, 3, Neighbourhood::four);
  EXPECT_EQ(four.degree(4), 4);
  EXPECT_EQ(four.arcCount(), 2 * 12);
  for (int arc = 0; arc < eight.arcCount(); ++arc)
    EXPECT_EQ(eight.reverse(eight.reverse(arc)), arc);
}

TEST(GridGraph, ObstacleAndUnclassifiedCellsAreNotVariables)
{
  std::vector<bool> mask(9, true);
  mask[4] = false; // the centre holds an obstacle
  const GridGraph graph(3, 3, mask);
  EXPECT_EQ(graph.size(), 8);
  EXPECT_EQ(graph.variableOf(4), -1);
  EXPECT_EQ(graph.cell(4), 5);
  EXPECT_EQ(graph.degree(graph.variableOf(1)), 4); // its neighbours 0, 2, 3, 5 — not the centre
  EXPECT_THROW(GridGraph(3, 3, std::vector<bool>(8, true)), pcl_terrain::InvalidParameter);
}

TEST(GridCrf, ContrastEnergyByHandOnTwoCells)
{
  const GridGraph graph = fullGrid(1, 2);
  Eigen::MatrixXd p(2, 2), appearance(2, 3);
  p << 0.7, 0.3, 0.2, 0.8;
  appearance << 0.1, 0.2, 0.3, 0.4, 0.2, 0.3; // squared difference 0.09
  const GridCrf crf = GridCrf::contrast(graph, p, appearance, 0.5, 2.0);
  EXPECT_NEAR(crf.totalEnergy({0, 1}), -0.5 * std::log(0.7) - 0.5 * std::log(0.8) + std::exp(-2.0 * 0.09), 1e-12);
  EXPECT_NEAR(crf.totalEnergy({0, 0}), -0.5 * std::log(0.7) - 0.5 * std::log(0.2), 1e-12);
  // Eq. 5.1 for cell 0 with label 1 next to label 1: no boundary.
  EXPECT_NEAR(crf.localEnergy({0, 1}, 0, 1), -0.5 * std::log(0.3), 1e-12);
  EXPECT_NEAR(crf.localEnergy({0, 1}, 0, 0), -0.5 * std::log(0.7) + std::exp(-0.18), 1e-12);
}

TEST(GridCrf, AdjacencyEnergyByHandOnTwoCells)
{
  const GridGraph graph = fullGrid(1, 2);
  Eigen::MatrixXd p(2, 2);
  p << 0.7, 0.3, 0.2, 0.8;
  const GridCrf crf = GridCrf::adjacency(graph, p, twoClassAdjacency(), 0.5, 2.0);
  // Eq. 5.2 with |N_i| = 1 for both cells; Eq. 5.3: p(y_j | x_j, y_i) = p(y_j|x_j) p(y_j|y_i) / p(y_j).
  const double unary = -0.5 * std::log(0.7) - 0.5 * std::log(0.8);
  const double arc_01 = -2.0 * std::log(0.8 * 0.2 / 0.4);
  const double arc_10 = -2.0 * std::log(0.7 * 0.3 / 0.6);
  EXPECT_NEAR(crf.totalEnergy({0, 1}), unary + arc_01 + arc_10, 1e-12);
  // Changing y_0 changes cell 0's own term and cell 1's term about y_0.
  EXPECT_NEAR(crf.localEnergy({0, 1}, 0, 0), -0.5 * std::log(0.7) + arc_01 + arc_10, 1e-12);
}

TEST(GridCrf, PottsMrfEnergyByHandOnAThreeByThreeGrid)
{
  const GridGraph graph = fullGrid(3, 3);
  GaussianClassModel model;
  model.means.resize(2, 1);
  model.means << 0.0, 1.0;
  model.deviations = Eigen::MatrixXd::Ones(2, 1);
  const Eigen::MatrixXd features = Eigen::MatrixXd::Zero(9, 1); // at class 0's mean
  const GridCrf mrf = GridCrf::potts(graph, features, model, 1.5);
  const double unary0 = std::log(std::sqrt(2.0 * M_PI));
  const double unary1 = 0.5 + std::log(std::sqrt(2.0 * M_PI));
  // All equal: each of the 20 edges contributes β ψ = −β (Eq. 2.49).
  EXPECT_NEAR(mrf.totalEnergy(std::vector<int>(9, 0)), 9 * unary0 - 20 * 1.5, 1e-12);
  // The centre alone different: its 8 edges turn from −β to +β.
  std::vector<int> centre(9, 0);
  centre[4] = 1;
  EXPECT_NEAR(mrf.totalEnergy(centre), 8 * unary0 + unary1 - 12 * 1.5 + 8 * 1.5, 1e-12);
  EXPECT_NEAR(mrf.localEnergy(centre, 4, 1), unary1 + 8 * 1.5, 1e-12);
}

TEST(GridCrf, ContrastLocalEnergyOfTheCentreByHand)
{
  const GridGraph graph = fullGrid(3, 3);
  Eigen::MatrixXd p = Eigen::MatrixXd::Constant(9, 3, 0.2);
  p.col(0).setConstant(0.6);
  Eigen::MatrixXd appearance(9, 1);
  appearance << 0, 1, 2, 3, 4, 5, 6, 7, 8;
  const GridCrf crf = GridCrf::contrast(graph, p, appearance, 1.0, 0.1);
  std::vector<int> labels{0, 1, 2, 0, 0, 1, 2, 0, 0};
  double expected = -std::log(0.2); // centre with label 1
  for (const int j : {0, 1, 2, 3, 5, 6, 7, 8})
    if (labels[static_cast<std::size_t>(j)] != 1)
      expected += std::exp(-0.1 * (4 - j) * (4 - j));
  EXPECT_NEAR(crf.localEnergy(labels, 4, 1), expected, 1e-12);
}

TEST(GridCrf, ProbabilitiesAreClampedAwayFromZero)
{
  const GridGraph graph = fullGrid(1, 1);
  Eigen::MatrixXd p(1, 2);
  p << 1.0, 0.0;
  const GridCrf crf = GridCrf::contrast(graph, p, Eigen::MatrixXd::Zero(1, 1), 1.0, 1.0);
  EXPECT_TRUE(std::isfinite(crf.totalEnergy({1})));
  EXPECT_NEAR(crf.totalEnergy({1}), -std::log(1e-6), 1e-9);
}

TEST(AdjacencyModel, CountsAdjacentLabelsWithSmoothing)
{
  // 1 × 3 grid labelled 0 0 1: arcs 0→0 twice, 0→1 once, 1→0 once.
  const std::vector<GridGraph> graphs{fullGrid(1, 3)};
  const AdjacencyModel model = AdjacencyModel::count(graphs, {{0, 0, 1}}, 2, 1.0);
  EXPECT_NEAR(model.conditional(0, 0), 3.0 / 5.0, 1e-12);
  EXPECT_NEAR(model.conditional(0, 1), 2.0 / 5.0, 1e-12);
  EXPECT_NEAR(model.conditional(1, 0), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(model.conditional(1, 1), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(model.prior(0), 3.0 / 5.0, 1e-12);
  EXPECT_NO_THROW(model.validate(2));
  EXPECT_THROW(AdjacencyModel::count(graphs, {{0, 3, 1}}, 2), pcl_terrain::InvalidParameter);
}

TEST(GaussianClassModel, FitsMeansAndDeviationsPerClass)
{
  Eigen::MatrixXd features(4, 2);
  features << 1, 10, 3, 14, 5, 0, 5, 0;
  const GaussianClassModel model = GaussianClassModel::fit(features, {0, 0, 1, 1}, 2, 1e-3);
  EXPECT_DOUBLE_EQ(model.means(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(model.means(0, 1), 12.0);
  EXPECT_DOUBLE_EQ(model.deviations(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(model.deviations(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(model.deviations(1, 0), 1e-3); // floored
  EXPECT_THROW(GaussianClassModel::fit(features, {0, 0, 0, 0}, 2), pcl_terrain::InvalidParameter);
}

TEST(GridCrf, RejectsBadParameters)
{
  const GridGraph graph = fullGrid(1, 2);
  const Eigen::MatrixXd p = Eigen::MatrixXd::Constant(2, 2, 0.5);
  try {
    GridCrf::contrast(graph, p, Eigen::MatrixXd::Zero(2, 3), 0.0, 1.0);
    FAIL();
  }
  catch (const pcl_terrain::InvalidParameter& e) {
    EXPECT_NE(e.message().find("lambda = 0; expected > 0"), std::string::npos) << e.message();
  }
  EXPECT_THROW(GridCrf::adjacency(graph, p, twoClassAdjacency(), -1.0, 1.0), pcl_terrain::InvalidParameter);
  EXPECT_THROW(GridCrf::contrast(graph, p, Eigen::MatrixXd::Zero(3, 3), 1.0, 1.0), pcl_terrain::InvalidParameter);
  AdjacencyModel bad = twoClassAdjacency();
  bad.conditional(0, 0) = 0.9; // row no longer sums to 1
  EXPECT_THROW(GridCrf::adjacency(graph, p, bad, 1.0, 1.0), pcl_terrain::InvalidParameter);
}

} // namespace
