// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Localization per frame (Tab. 6.2: 29.9 ms with 2000 particles): motion update, Eq. 6.8–6.10
// for every particle, estimate and selective resampling, on a 36 m × 36 m patchwork map with
// the 49 cells of an FX6-like view (and with an object layer, the occupied cells also object
// cells); and low-variance resampling beside multinomial resampling
// by binary search on the cumulative weights. PCL has no Monte Carlo localization to set beside
// the filter (pcl::tracking's particle filter tracks an object's 6-D pose against a cloud).

#include <pcl_terrain/localization/monte_carlo_localization.h>
#include <pcl_terrain/localization/resampling.h>

#include <terrain_world.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace pcl_terrain;

/** One lap of a circle of radius 10 m around (18, 18), 0.1 m per frame, with the observation
 * of every frame (10 % wrong labels). */
struct Lap {
  std::vector<Pose2d> truth;
  std::vector<LocalizationObservation> observations;
};

const pcl_terrain_test::ClassAt&
world()
{
  static const pcl_terrain_test::ClassAt patchwork = pcl_terrain_test::patchworkWorld();
  return patchwork;
}

const Lap&
lap()
{
  static const Lap frames = [] {
    Lap l;
    std::mt19937 rng{3};
    for (int k = 0; k < 628; ++k) {
      const double a = 0.01 * k;
      l.truth.emplace_back(18.0 + 10.0 * std::cos(a), 18.0 + 10.0 * std::sin(a), normalizeAngle(a + M_PI / 2.0));
      l.observations.push_back(pcl_terrain_test::observe(world(), l.truth.back(), rng));
    }
    return l;
  }();
  return frames;
}

/** The filter over the lap on `map`, one frame per iteration, N = state.range(0). */
void
runLap(benchmark::State& state, const TerrainMap& map, const std::vector<LocalizationObservation>& observations,
       const std::vector<std::string>& object_classes)
{
  MonteCarloLocalizationParameters parameters;
  parameters.particles = static_cast<int>(state.range(0));
  MonteCarloLocalization mcl(map, pcl_terrain_test::worldClasses(), parameters, object_classes);
  const Lap& frames = lap();
  mcl.initializeAround(frames.truth[0]);
  std::size_t k = 0;
  int resampled = 0;
  double error_sum = 0.0;
  for (auto _ : state) {
    // The truth is the odometry: the filter's own noise is what the particles spread by.
    const LocalizationResult result = mcl.update(frames.truth[k], observations[k]);
    resampled += result.resampled ? 1 : 0;
    error_sum += (result.pose.head<2>() - frames.truth[k].head<2>()).norm();
    benchmark::DoNotOptimize(result.pose.data());
    k = (k + 1) % frames.truth.size();
  }
  double object_cells = 0.0;
  for (const LocalizationObservation& observation : observations)
    object_cells += static_cast<double>(observation.object_cells.cols());
  state.counters["cells"] = static_cast<double>(observations[0].terrain_cells.cols() + observations[0].occupied_cells.cols());
  state.counters["object_cells"] = object_cells / static_cast<double>(observations.size());
  state.counters["resampled"] = static_cast<double>(resampled) / static_cast<double>(state.iterations());
  state.counters["mean_error_m"] = error_sum / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void
BM_LocalizationFrame(benchmark::State& state)
{
  static const TerrainMap map = pcl_terrain_test::makeWorldMap(world(), 36.0, 36.0);
  runLap(state, map, lap().observations, {});
}
BENCHMARK(BM_LocalizationFrame)->Arg(500)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

/** The same with an object layer (§6.6) of two classes over the whole map, `wall` (p = 0.9) on
 * the walls and `other` elsewhere, and eight object cells per frame, the first eight terrain cells
 * labelled `other`: more than the two or three of a campus frame with objects
 * (docs/results-localization.md), to show the term's cost per cell. */
void
BM_LocalizationFrameWithObjects(benchmark::State& state)
{
  static const TerrainMap map = [] {
    const TerrainMap terrain = pcl_terrain_test::makeWorldMap(world(), 36.0, 36.0);
    TerrainMapParameters parameters = terrain.parameters();
    parameters.object_class_names = {"wall", "other"};
    TerrainMap objects(parameters, terrain.origin(), terrain.size());
    for (int cell = 0; cell < terrain.cellCount(); ++cell) {
      objects.classProbabilities().col(cell) = terrain.classProbabilities().col(cell);
      objects.heights()[cell] = terrain.heights()[cell];
      objects.heightVariances()[cell] = terrain.heightVariances()[cell];
      objects.observations()[cell] = terrain.observations()[cell];
      if (terrain.heights()[cell] > 0.5f)
        objects.objectProbabilities().col(cell) << 0.9f, 0.1f;
      else
        objects.objectProbabilities().col(cell) << 0.1f, 0.9f;
    }
    return objects;
  }();
  static const std::vector<LocalizationObservation> observations = [] {
    std::vector<LocalizationObservation> with_objects = lap().observations;
    for (LocalizationObservation& observation : with_objects) {
      const Eigen::Index cells = std::min<Eigen::Index>(8, observation.terrain_cells.cols());
      observation.object_cells = observation.terrain_cells.leftCols(cells);
      observation.object_labels.assign(static_cast<std::size_t>(cells), 1);
    }
    return with_objects;
  }();
  runLap(state, map, observations, map.parameters().object_class_names);
}
BENCHMARK(BM_LocalizationFrameWithObjects)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

/** Multinomial resampling: `count` independent uniforms, each placed on the cumulative weights
 * by binary search, O(count log N). */
void
multinomialResample(const std::vector<double>& weights, int count, std::mt19937& rng, std::vector<double>& cumulative,
                    std::vector<int>& drawn)
{
  cumulative.resize(weights.size());
  std::partial_sum(weights.begin(), weights.end(), cumulative.begin());
  std::uniform_real_distribution<double> uniform(0.0, cumulative.back());
  drawn.resize(static_cast<std::size_t>(count));
  for (int& index : drawn)
    index = static_cast<int>(std::min<std::ptrdiff_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), uniform(rng)) - cumulative.begin(),
        static_cast<std::ptrdiff_t>(weights.size()) - 1));
}

std::vector<double>
randomWeights(int n)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::vector<double> weights(static_cast<std::size_t>(n));
  for (double& w : weights)
    w = weight(rng);
  return weights;
}

/** Both resamplers, drawing 50 N from the same weights (each index expected ≥ 9 times), must
 * draw in proportion: χ² below its 0.999 quantile, ≈ N + 4.4 √(2N) for N − 1 degrees of
 * freedom; abort otherwise. */
void
checkProportional(const std::vector<double>& weights, const std::vector<int>& drawn, const char* name)
{
  std::vector<int> counts(weights.size(), 0);
  for (const int i : drawn)
    ++counts[static_cast<std::size_t>(i)];
  double total = 0.0, chi2 = 0.0;
  for (const double w : weights)
    total += w;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double expected = static_cast<double>(drawn.size()) * weights[i] / total;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  const double n = static_cast<double>(weights.size());
  if (chi2 > n + 4.4 * std::sqrt(2.0 * n)) {
    std::fprintf(stderr, "%s: chi2 = %g for %zu indices; not proportional\n", name, chi2, weights.size());
    std::abort();
  }
}

void
BM_LowVarianceResample(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const std::vector<double> weights = randomWeights(n);
  std::mt19937 rng{1};
  std::vector<int> drawn;
  lowVarianceResample(weights, 50 * n, rng, drawn);
  checkProportional(weights, drawn, "low-variance");
  for (auto _ : state) {
    lowVarianceResample(weights, n, rng, drawn);
    benchmark::DoNotOptimize(drawn.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_LowVarianceResample)->Arg(500)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

void
BM_MultinomialResample(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const std::vector<double> weights = randomWeights(n);
  std::mt19937 rng{1};
  std::vector<double> cumulative;
  std::vector<int> drawn;
  multinomialResample(weights, 50 * n, rng, cumulative, drawn);
  checkProportional(weights, drawn, "multinomial");
  for (auto _ : state) {
    multinomialResample(weights, n, rng, cumulative, drawn);
    benchmark::DoNotOptimize(drawn.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_MultinomialResample)->Arg(500)->Arg(2000)->Arg(10000)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
