// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/crf/inference.h>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace pcl_terrain::crf;

GridGraph
allCellsGrid(int rows, int cols)
{
  return GridGraph(rows, cols, std::vector<bool>(static_cast<std::size_t>(rows * cols), true));
}

/** Random cell-wise probabilities (rows sum to 1) and appearance vectors. */
struct RandomProblem {
  Eigen::MatrixXd probabilities;
  Eigen::MatrixXd appearance;
};

RandomProblem
randomProblem(int variables, int classes, std::mt19937& rng)
{
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  RandomProblem problem;
  problem.probabilities.resize(variables, classes);
  problem.appearance.resize(variables, 3);
  for (int i = 0; i < variables; ++i) {
    for (int k = 0; k < classes; ++k)
      problem.probabilities(i, k) = uniform(rng);
    problem.probabilities.row(i) /= problem.probabilities.row(i).sum();
    for (int d = 0; d < 3; ++d)
      problem.appearance(i, d) = uniform(rng);
  }
  return problem;
}

double
classificationRate(const std::vector<int>& labels, const std::vector<int>& truth, int classes)
{
  std::vector<double> hits(static_cast<std::size_t>(classes)), totals(static_cast<std::size_t>(classes));
  for (std::size_t i = 0; i < truth.size(); ++i) {
    totals[static_cast<std::size_t>(truth[i])] += 1.0;
    hits[static_cast<std::size_t>(truth[i])] += labels[i] == truth[i];
  }
  double sum = 0.0;
  int present = 0;
  for (int k = 0; k < classes; ++k)
    if (totals[static_cast<std::size_t>(k)] > 0) {
      sum += hits[static_cast<std::size_t>(k)] / totals[static_cast<std::size_t>(k)];
      ++present;
    }
  return sum / present;
}

TEST(Inference, InitializationTakesTheMostProbableLabel)
{
  const GridGraph graph = allCellsGrid(1, 3);
  Eigen::MatrixXd p(3, 3);
  p << 0.2, 0.5, 0.3, 0.6, 0.3, 0.1, 0.1, 0.1, 0.8;
  const GridCrf crf = GridCrf::contrast(graph, p, Eigen::MatrixXd::Zero(3, 1), 1.0, 1.0);
  EXPECT_EQ(initialLabels(crf), (std::vector<int>{1, 0, 2}));
}

TEST(Inference, AnnealingReachesTheExactMinimumForMostSeedsAndNeverEndsAboveItsStart)
{
  std::mt19937 rng{42};
  int exact = 0, runs = 0;
  for (int problem_index = 0; problem_index < 8; ++problem_index) {
    const GridGraph graph = allCellsGrid(3, 3);
    const RandomProblem problem = randomProblem(9, 3, rng);
    const GridCrf contrast = GridCrf::contrast(graph, problem.probabilities, problem.appearance, 0.5, 2.0);
    const GridCrf adjacency = GridCrf::adjacency(
        graph, problem.probabilities, AdjacencyModel::count({graph}, {{0, 0, 1, 0, 1, 1, 2, 2, 1}}, 3), 0.5, 2.0);
    for (const GridCrf* crf : {&contrast, &adjacency}) {
      const InferenceResult best = exactMinimum(*crf);
      for (std::uint32_t seed = 1; seed <= 5; ++seed) {
        AnnealingParameters parameters;
        parameters.seed = seed;
        const InferenceResult annealed = anneal(*crf, parameters);
        EXPECT_LE(annealed.energy, annealed.initial_energy + 1e-12);
        EXPECT_NEAR(annealed.energy, crf->totalEnergy(annealed.labels), 1e-9);
        EXPECT_GE(annealed.energy, best.energy - 1e-9);
        exact += annealed.energy <= best.energy + 1e-9;
        ++runs;
      }
    }
  }
  EXPECT_GE(exact, runs * 8 / 10) << exact << " of " << runs << " runs reached the exact minimum";
}

TEST(Inference, IcmDescendsFromTheInitialization)
{
  std::mt19937 rng{7};
  const GridGraph graph = allCellsGrid(4, 4);
  const RandomProblem problem = randomProblem(16, 4, rng);
  const GridCrf crf = GridCrf::contrast(graph, problem.probabilities, problem.appearance, 0.5, 1.0);
  const InferenceResult result = icm(crf);
  EXPECT_LE(result.energy, result.initial_energy);
  for (std::size_t s = 1; s < result.energy_trace.size(); ++s)
    EXPECT_LE(result.energy_trace[s], result.energy_trace[s - 1] + 1e-12); // greedy: never up
  // A local minimum: no single change lowers the energy.
  for (int i = 0; i < graph.size(); ++i)
    for (int k = 0; k < 4; ++k)
      EXPECT_GE(crf.localEnergy(result.labels, i, k) + 1e-12, crf.localEnergy(result.labels, i, result.labels[i]));
}

TEST(Inference, AnnealingIsDeterministicForASeedInBothVisitOrders)
{
  std::mt19937 rng{3};
  const GridGraph graph = allCellsGrid(5, 5);
  const RandomProblem problem = randomProblem(25, 4, rng);
  const GridCrf crf = GridCrf::contrast(graph, problem.probabilities, problem.appearance, 0.5, 2.0);
  for (const bool random_order : {false, true}) {
    AnnealingParameters parameters;
    parameters.random_order = random_order;
    parameters.seed = 11;
    const InferenceResult a = anneal(crf, parameters), b = anneal(crf, parameters);
    EXPECT_EQ(a.labels, b.labels);
    EXPECT_EQ(a.energy_trace, b.energy_trace);
    EXPECT_LE(a.iterations, parameters.max_iterations);
  }
}

TEST(Inference, RecomputedProbabilitiesFollowEq67AndSumToOne)
{
  const GridGraph graph = allCellsGrid(1, 2);
  Eigen::MatrixXd p(2, 2);
  p << 0.7, 0.3, 0.2, 0.8;
  AdjacencyModel model;
  model.conditional.resize(2, 2);
  model.conditional << 0.8, 0.2, 0.3, 0.7;
  model.prior.resize(2);
  model.prior << 0.6, 0.4;
  const Eigen::MatrixXd q = recomputeProbabilities(graph, p, {0, 1}, model);
  // Cell 0, neighbour label 1: p(y|x)/p(y) · p(y | 1) = (0.7/0.6·0.3, 0.3/0.4·0.7).
  const double a = 0.7 / 0.6 * 0.3, b = 0.3 / 0.4 * 0.7;
  EXPECT_NEAR(q(0, 0), a / (a + b), 1e-12);
  EXPECT_NEAR(q(0, 1), b / (a + b), 1e-12);
  std::mt19937 rng{5};
  const GridGraph big = allCellsGrid(4, 5);
  const RandomProblem problem = randomProblem(20, 3, rng);
  AdjacencyModel three = AdjacencyModel::count({big}, {std::vector<int>(20, 1)}, 3);
  const Eigen::MatrixXd rows = recomputeProbabilities(big, problem.probabilities, std::vector<int>(20, 2), three);
  for (int i = 0; i < rows.rows(); ++i)
    EXPECT_NEAR(rows.row(i).sum(), 1.0, 1e-12);
}

// Fig. 5.3: asphalt next to grass, but the cell-wise result calls most cells gravel. Eq. 5.1
// smooths towards the wrong majority; Eq. 5.2 with the campus's adjacency statistics (gravel
// is rarely next to asphalt or grass) repairs it.
TEST(Inference, Fig53AdjacencyEnergyRepairsWhatContrastEnergyMakesWorse)
{
  constexpr int asphalt = 0, grass = 2, gravel = 3, classes = 4, rows = 4, cols = 6;
  const GridGraph graph = allCellsGrid(rows, cols);
  std::vector<int> truth(rows * cols);
  Eigen::MatrixXd p(rows * cols, classes), appearance(rows * cols, 3);
  for (int i = 0; i < rows * cols; ++i) {
    const int col = i % cols;
    truth[i] = col < cols / 2 ? asphalt : grass;
    // Every third cell is classified right; the others lean to gravel.
    const bool right = i % 3 == 0;
    p.row(i).setConstant(0.1);
    p(i, truth[i]) = right ? 0.6 : 0.35;
    p(i, gravel) = right ? 0.2 : 0.45;
    appearance.row(i) = truth[i] == asphalt ? Eigen::RowVector3d(0.4, 0.4, 0.4) : Eigen::RowVector3d(0.2, 0.6, 0.2);
  }
  AdjacencyModel campus; // counted elsewhere on the campus: gravel borders only gravel
  campus.conditional.resize(classes, classes);
  campus.conditional << 0.80, 0.08, 0.11, 0.01, //
      0.10, 0.80, 0.09, 0.01,                    //
      0.11, 0.08, 0.80, 0.01,                    //
      0.01, 0.01, 0.01, 0.97;
  campus.prior = Eigen::Vector4d::Constant(0.25);

  const std::vector<int> cellwise = initialLabels(GridCrf::adjacency(graph, p, campus, 0.5, 2.0));
  const double cellwise_rate = classificationRate(cellwise, truth, classes);
  const double contrast_rate =
      classificationRate(anneal(GridCrf::contrast(graph, p, appearance, 0.5, 2.0)).labels, truth, classes);
  // β of Eq. 5.2 is its own parameter (learned separately from Eq. 5.1's β = 2 of §5.4).
  const GridCrf adjacency = GridCrf::adjacency(graph, p, campus, 0.5, 0.5);
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    AnnealingParameters parameters;
    parameters.seed = seed;
    EXPECT_GT(classificationRate(anneal(adjacency, parameters).labels, truth, classes), 0.9) << "seed " << seed;
  }
  EXPECT_NEAR(cellwise_rate, 1.0 / 3.0, 0.05);
  EXPECT_LT(contrast_rate, cellwise_rate);
}

TEST(Inference, RejectsBadAnnealingParameters)
{
  const GridGraph graph = allCellsGrid(1, 2);
  const GridCrf crf = GridCrf::contrast(graph, Eigen::MatrixXd::Constant(2, 2, 0.5), Eigen::MatrixXd::Zero(2, 1), 1, 1);
  const auto message = [&](AnnealingParameters parameters) {
    try {
      anneal(crf, parameters);
    }
    catch (const pcl_terrain::InvalidParameter& e) {
      return e.message();
    }
    return std::string("accepted");
  };
  AnnealingParameters p;
  p.cooling = 1.0;
  EXPECT_NE(message(p).find("cooling = 1; expected < 1"), std::string::npos) << message(p);
  p = {};
  p.max_iterations = 0;
  EXPECT_NE(message(p).find("max_iterations = 0; expected >= 1"), std::string::npos) << message(p);
  p = {};
  p.initial_temperature = -2.0;
  EXPECT_NE(message(p).find("initial_temperature = -2"), std::string::npos) << message(p);
  EXPECT_THROW(exactMinimum(GridCrf::contrast(allCellsGrid(5, 5), Eigen::MatrixXd::Constant(25, 4, 0.25),
                                              Eigen::MatrixXd::Zero(25, 1), 1, 1)),
               pcl_terrain::InvalidParameter);
}

} // namespace
