// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Spatial refinement of one frame (Tab. 5.3): simulated annealing with Eq. 5.2 and Eq. 5.1 on
// the grid of a 29 × 59 FX6 frame, beside ICM; the energies reached are reported as counters.

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/crf/inference.h>
#include <pcl_terrain/grid/cell_labels.h>
#include <pcl_terrain/pipeline/lidar_grid_pipeline.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace pcl_terrain;

/** The grid of the campus scan, its classifiable cells as variables, with cell-wise
 * probabilities that favour the true class (0.5) but err often, and mean-RGB-like appearance. */
struct FrameProblem {
  crf::GridGraph graph{0, 0, {}};
  Eigen::MatrixXd probabilities;
  Eigen::MatrixXd appearance;
  crf::AdjacencyModel adjacency;
};

FrameProblem
makeProblem(bool all_cells_in_view)
{
  simulation::AngularScanOptions scan;
  const auto frame = simulation::scanScene(simulation::SyntheticScene::campusPatch(), scan);
  PipelineConfig config;
  config.ground.mounting = scan.mounting;
  if (all_cells_in_view)
    config.grid.min_points = 1; // as if the camera classified every cell with points (§5.4)
  LidarGridPipeline pipeline(config);
  const auto result = pipeline.process(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(frame.cloud));
  const int classes = 5;
  const std::vector<int> truth_of_cell = majorityCellLabels(result.grid, frame.labels, classes + 1);
  std::vector<bool> is_variable(static_cast<std::size_t>(result.grid.size()));
  for (int c = 0; c < result.grid.size(); ++c)
    is_variable[static_cast<std::size_t>(c)] = result.grid.isClassifiable(c) && truth_of_cell[c] >= 0 && truth_of_cell[c] < classes;

  FrameProblem problem;
  problem.graph = crf::GridGraph(result.grid.rows(), result.grid.cols(), is_variable);
  const int m = problem.graph.size();
  std::mt19937 rng{42};
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  problem.probabilities.resize(m, classes);
  problem.appearance.resize(m, 3);
  std::vector<int> truth(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    truth[static_cast<std::size_t>(i)] = truth_of_cell[problem.graph.cell(i)];
    for (int k = 0; k < classes; ++k)
      problem.probabilities(i, k) = uniform(rng) + (k == truth[static_cast<std::size_t>(i)] ? 1.0 : 0.0);
    problem.probabilities.row(i) /= problem.probabilities.row(i).sum();
    for (int d = 0; d < 3; ++d)
      problem.appearance(i, d) = 0.2 * truth[static_cast<std::size_t>(i)] / classes + 0.1 * uniform(rng);
  }
  problem.adjacency = crf::AdjacencyModel::count({problem.graph}, {truth}, classes);
  return problem;
}

const FrameProblem&
problem(bool all_cells)
{
  static const FrameProblem lidar_cells = makeProblem(false);
  static const FrameProblem all = makeProblem(true);
  return all_cells ? all : lidar_cells;
}

crf::GridCrf
makeCrf(const FrameProblem& p, bool adjacency)
{
  // λ = 0.5, β = 2 (§5.4) for Eq. 5.1; β = 0.5 for Eq. 5.2 (see tests/crf, Fig. 5.3 case).
  return adjacency ? crf::GridCrf::adjacency(p.graph, p.probabilities, p.adjacency, 0.5, 0.5)
                   : crf::GridCrf::contrast(p.graph, p.probabilities, p.appearance, 0.5, 2.0);
}

void
reportEnergies(benchmark::State& state, const crf::GridCrf& crf, double reached)
{
  crf::AnnealingParameters long_run;
  long_run.initial_temperature = 5.0;
  long_run.cooling = 0.995;
  long_run.max_iterations = 2000;
  long_run.threshold = 0.0;
  state.counters["variables"] = crf.graph().size();
  state.counters["E_reached"] = reached;
  state.counters["E_init"] = crf.totalEnergy(crf::initialLabels(crf));
  state.counters["E_icm"] = crf::icm(crf).energy;
  state.counters["E_long_anneal"] = crf::anneal(crf, long_run).energy;
}

void
BM_Anneal(benchmark::State& state)
{
  const bool adjacency = state.range(0) == 52;
  const FrameProblem& p = problem(state.range(1) == 1);
  double energy = 0.0;
  for (auto _ : state) {
    // The energy tables are built per frame, so they are part of the time.
    const crf::GridCrf crf = makeCrf(p, adjacency);
    const crf::InferenceResult result = crf::anneal(crf);
    energy = result.energy;
    benchmark::DoNotOptimize(result.labels.data());
  }
  reportEnergies(state, makeCrf(p, adjacency), energy);
  state.SetItemsProcessed(state.iterations() * p.graph.size());
}
// Args: equation (52 = Eq. 5.2, 51 = Eq. 5.1), cells (0 = LiDAR-classifiable, 1 = all with points)
BENCHMARK(BM_Anneal)->Args({52, 0})->Args({51, 0})->Args({52, 1})->Args({51, 1})->Unit(benchmark::kMicrosecond);

void
BM_Icm(benchmark::State& state)
{
  const FrameProblem& p = problem(state.range(1) == 1);
  for (auto _ : state) {
    const crf::GridCrf crf = makeCrf(p, state.range(0) == 52);
    benchmark::DoNotOptimize(crf::icm(crf).labels.data());
  }
}
BENCHMARK(BM_Icm)->Args({52, 0})->Args({51, 0})->Args({52, 1})->Args({51, 1})->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
