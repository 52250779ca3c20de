// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The inputs of the per-stage benchmarks, built once outside the timed loops: the FX6-like
// campus frame and the real KITTI scan, each as raw input, after filtering (§4.3.1) and with its
// ground plane (§4.3.2), so that each stage is timed on what the previous one hands it.

#include <kitti_scan.h>

#include <pcl_terrain/filters/invalid_return_filter.h>
#include <pcl_terrain/filters/radius_outlier_filter.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace pcl_terrain_test {

using BenchCloud = pcl::PointCloud<pcl::PointXYZI>;

/** \brief One input frame at every stage. */
struct StagedFrame {
  std::string name;
  BenchCloud::Ptr raw;                    ///< as the sensor gives it
  bool remove_zero_intensity{true};       ///< FX6: intensity 0 = no return; KITTI: a dark surface
  BenchCloud::Ptr valid;                  ///< invalid returns NaN in place (keep organized)
  pcl::IndicesPtr kept;                   ///< radius-outlier inliers, indices into valid
  pcl_terrain::GroundPlaneTrackerParameters ground_parameters;
  pcl_terrain::GroundPlaneEstimate ground; ///< steady-state estimate of valid[kept]
};

/** \brief Prints the reason and aborts: a benchmark whose outputs disagree measures nothing. */
[[noreturn]] inline void
benchmarkFailure(const std::string& what)
{
  std::fprintf(stderr, "BENCHMARK SETUP CHECK FAILED: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/** \brief Filters and grounds a raw frame as the pipeline does; the tracker is run `warm_up`
 * times first, so that the estimate is the steady state of a tracker that has seen the scene. */
inline StagedFrame
stageFrame(std::string name, BenchCloud::Ptr raw, bool remove_zero_intensity,
           const pcl_terrain::GroundPlaneTrackerParameters& ground_parameters, int warm_up = 10)
{
  StagedFrame frame;
  frame.name = std::move(name);
  frame.raw = std::move(raw);
  frame.remove_zero_intensity = remove_zero_intensity;
  frame.ground_parameters = ground_parameters;

  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> invalid;
  invalid.setRemoveZeroIntensity(remove_zero_intensity);
  invalid.setKeepOrganized(true);
  invalid.setInputCloud(frame.raw);
  frame.valid = pcl::make_shared<BenchCloud>();
  invalid.filter(*frame.valid);

  pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> outliers;
  outliers.setInputCloud(frame.valid);
  frame.kept = pcl::make_shared<pcl::Indices>();
  outliers.filter(*frame.kept);

  pcl_terrain::GroundPlaneTracker<pcl::PointXYZI> tracker(ground_parameters);
  tracker.setInputCloud(frame.valid);
  tracker.setIndices(frame.kept);
  for (int i = 0; i < warm_up; ++i)
    tracker.segment(frame.ground);
  if (!frame.ground.reference_updated)
    benchmarkFailure(frame.name + ": the tracker does not accept the frame's ground plane");
  return frame;
}

/** \brief The simulated FX6 frame: 29 × 59 over 50° × 60° of SyntheticScene::campusPatch(),
 * sensor 0.5 m high, 25° down, with its default invalid returns and outliers. */
inline const StagedFrame&
campusFrame()
{
  static const StagedFrame frame = [] {
    const pcl_terrain::simulation::AngularScanOptions options;
    auto raw = pcl::make_shared<BenchCloud>(
        pcl_terrain::simulation::scanScene(pcl_terrain::simulation::SyntheticScene::campusPatch(), options).cloud);
    pcl_terrain::GroundPlaneTrackerParameters ground;
    ground.mounting = options.mounting;
    return stageFrame("campus", raw, true, ground);
  }();
  return frame;
}

/** \brief SemanticKITTI 00 scan 0 (HDL-64E, about 124 000 points, sensor 1.73 m above a level
 * road), or nullptr when the shared data is absent. Its remission 0 is a dark surface, not a
 * missing return, so only non-finite points are invalid. */
inline const StagedFrame*
kittiFrame()
{
  static const std::optional<StagedFrame> frame = []() -> std::optional<StagedFrame> {
    auto raw = readKittiScan(kittiScanPath());
    if (!raw)
      return std::nullopt;
    pcl_terrain::GroundPlaneTrackerParameters ground;
    ground.mounting = pcl_terrain::SensorMounting{1.73f, 0.0f, 0.0f};
    return stageFrame("kitti", raw, false, ground, 3);
  }();
  return frame ? &*frame : nullptr;
}

/** \brief Registers one timed stage, in microseconds, with `items` points per iteration.
 * \param[in] make_step called once per run, outside the timing, to set the stage up; returns
 * the step timed per iteration, whose result goes through benchmark::DoNotOptimize
 */
template <typename MakeStep>
void
registerStage(const std::string& name, std::int64_t items, MakeStep make_step)
{
  benchmark::RegisterBenchmark(name.c_str(), [items, make_step](benchmark::State& state) {
    auto step = make_step();
    for (auto _ : state) {
      benchmark::DoNotOptimize(step());
      benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * items);
  })->Unit(benchmark::kMicrosecond);
}

/** \brief The main() of a stage benchmark: registers the stage on the campus frame and, when
 * the shared data is present, on the KITTI scan, then runs what the command line selects. */
template <typename RegisterFrame>
int
runStageBenchmarks(int argc, char** argv, RegisterFrame registerFrame)
{
  benchmark::Initialize(&argc, argv);
  registerFrame(campusFrame());
  if (const StagedFrame* kitti = kittiFrame())
    registerFrame(*kitti);
  else
    std::fprintf(stderr, "%s: KITTI benchmarks not registered\n", missingDataMessage(kittiScanPath()).c_str());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

} // namespace pcl_terrain_test
