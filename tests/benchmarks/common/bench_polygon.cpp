// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// isSimplePolygon, the O(n log n) Shamos–Hoey sweep, beside the test of every pair of edges it
// replaced (issue 15: a world polygon of 100 000 vertices hung), on simple polygons of n = 100 …
// 100 000 vertices (the pairs to 10 000), where both must look at the whole polygon: a star (short edges all around)
// and a comb (long parallel teeth, most edges near each other). Before timing, both verdicts
// are checked on each input.

#include <polygon_cases.h>

#include <pcl_terrain/common/polygon.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <random>

namespace {

using pcl_terrain::Polygon2f;

Polygon2f
star(std::size_t n)
{
  std::mt19937 rng{42};
  return pcl_terrain_test::starPolygon(n, rng);
}

/** A comb of about n vertices (4 per tooth and 3 for the back). */
Polygon2f
comb(std::size_t n)
{
  return pcl_terrain_test::combPolygon(static_cast<int>(n / 4));
}

/** Times check(make(n)) for n = state.range(0), after checking that it finds the polygon simple. */
template <typename Make, typename Check>
void
BM_IsSimple(benchmark::State& state, Make make, Check check)
{
  const Polygon2f polygon = make(static_cast<std::size_t>(state.range(0)));
  if (!check(polygon)) {
    std::cerr << "bench_polygon: a simple polygon of " << polygon.size() << " vertices was judged not simple\n";
    std::exit(1);
  }
  for (auto _ : state)
    benchmark::DoNotOptimize(check(polygon));
  state.counters["vertices"] = static_cast<double>(polygon.size());
  state.SetComplexityN(static_cast<benchmark::IterationCount>(polygon.size()));
}

} // namespace

BENCHMARK_CAPTURE(BM_IsSimple, sweep_star, star, pcl_terrain::isSimplePolygon)
    ->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
BENCHMARK_CAPTURE(BM_IsSimple, sweep_comb, comb, pcl_terrain::isSimplePolygon)
    ->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
// Every pair at 100 000 vertices is 5e9 segment tests, a minute or more a call on the loaded
// machine: the baseline stops at 10 000.
BENCHMARK_CAPTURE(BM_IsSimple, every_pair_star, star, pcl_terrain_test::bruteForceSimple)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNSquared);
BENCHMARK_CAPTURE(BM_IsSimple, every_pair_comb, comb, pcl_terrain_test::bruteForceSimple)
    ->RangeMultiplier(10)->Range(100, 10000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNSquared);
BENCHMARK_MAIN();
