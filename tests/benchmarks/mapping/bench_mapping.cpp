// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// The mapping stages per FX6 frame (Tab. 6.2) on the bundled simulated drive: temporal update
// (projection Eq. 6.1–6.3 + Bayes Eq. 6.4–6.6; Eq. 6.7 runs in the CRF step), elevation (§6.4),
// the whole spatio-temporal frame without and with the camera, and map growth over a long drive.
// No stock PCL/OpenCV counterpart exists for these stages; the centre-point rule is the
// simpler alternative to clipping, registered beside it.
#include <pcl_terrain/pipeline/spatio_temporal_pipeline.h>

#include "campus_drive.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>

namespace {

using pcl_terrain::SpatioTemporalPipeline;
using pcl_terrain::TerrainClassifier;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::CampusDrive;

const CampusDrive&
campus()
{
  static const CampusDrive drive = CampusDrive::load(100); // §4.6: 100 trees
  return drive;
}

/** Every frame classified with the CRF, its Eq. 6.7 distribution and its pose, on a map already
 * grown over the drive (the steady state of a map in use). */
struct MappedDrive {
  std::vector<pcl_terrain::TerrainClassification> classified;
  std::vector<Eigen::Isometry3d> map_T_ground;
  std::vector<Eigen::Matrix3Xf> points;
  TerrainMap map;
};

const MappedDrive&
mappedDrive()
{
  static const MappedDrive mapped = [] {
    const CampusDrive& c = campus();
    TerrainClassifier classifier(c.lidar_forest);
    classifier.setSpatialModel(c.spatial);
    SpatioTemporalPipeline pipeline(c.config, classifier);
    MappedDrive m{{}, {}, {}, TerrainMap(pipeline.mapParameters())};
    for (std::size_t i = 0; i < c.frames.size(); ++i) {
      const auto result = pipeline.process(c.drive.frames[i].cloud, c.drive.frames[i].world_T_lidar, c.drive.frames[i].record.stamp_s);
      m.classified.push_back(result.classification);
      m.map_T_ground.push_back(result.map_T_ground);
      m.points.push_back(pcl_terrain::gridPointsInMap(result.lidar, c.drive.frames[i].world_T_lidar));
    }
    m.map = pipeline.map();
    return m;
  }();
  return mapped;
}

void
temporalUpdate(benchmark::State& state, pcl_terrain::ProjectionMethod method)
{
  const MappedDrive& m = mappedDrive();
  const CampusDrive& c = campus();
  TerrainMap map = m.map;
  const pcl_terrain::CellProjector projector(method);
  const pcl_terrain::TemporalFusion fusion({}, map.classCount());
  std::vector<std::vector<bool>> labelled;
  for (const auto& classified : m.classified) {
    labelled.emplace_back(classified.cellwise.size());
    for (std::size_t cell = 0; cell < classified.cellwise.size(); ++cell)
      labelled.back()[cell] = classified.cellwise[cell] >= 0;
  }
  std::size_t frame = 0, cells = 0;
  for (auto _ : state) {
    const auto seen = projector.project(c.frames[frame].grid.geometry(), m.map_T_ground[frame],
                                        m.classified[frame].spatial_probabilities, labelled[frame], map);
    fusion.update(map, seen, 0.0);
    cells += seen.cells.size();
    benchmark::DoNotOptimize(map.classProbabilities().data());
    frame = (frame + 1) % m.classified.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["map_cells_per_frame"] = static_cast<double>(cells) / static_cast<double>(state.iterations());
}

void
BM_TemporalUpdateClippedArea(benchmark::State& state)
{
  temporalUpdate(state, pcl_terrain::ProjectionMethod::clipped_area);
}
BENCHMARK(BM_TemporalUpdateClippedArea)->Unit(benchmark::kMicrosecond);

void
BM_TemporalUpdateCentrePoint(benchmark::State& state)
{
  temporalUpdate(state, pcl_terrain::ProjectionMethod::centre_point);
}
BENCHMARK(BM_TemporalUpdateCentrePoint)->Unit(benchmark::kMicrosecond);

void
BM_ElevationUpdate(benchmark::State& state)
{
  const MappedDrive& m = mappedDrive();
  TerrainMap map = m.map;
  const pcl_terrain::ElevationFilter elevation;
  std::size_t frame = 0;
  for (auto _ : state) {
    elevation.update(map, m.points[frame], 1e-4f, 0.0);
    benchmark::DoNotOptimize(map.heights().data());
    frame = (frame + 1) % m.points.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ElevationUpdate)->Unit(benchmark::kMicrosecond);

/** The whole frame: filter → … → CRF → map → elevation. `camera`: frames with an image only. */
void
spatioTemporalFrame(benchmark::State& state, bool camera)
{
  const CampusDrive& c = campus();
  TerrainClassifier classifier(c.lidar_forest);
  if (camera)
    classifier.setCamera(c.camera);
  classifier.setSpatialModel(c.spatial);
  SpatioTemporalPipeline pipeline(c.config, classifier);
  std::vector<std::size_t> frames;
  for (std::size_t i = 0; i < c.drive.frames.size(); ++i)
    if (!camera || !c.drive.frames[i].image.empty())
      frames.push_back(i);
  std::size_t next = 0;
  double forest = 0.0, crf = 0.0, map = 0.0, elevation = 0.0, camera_ms = 0.0;
  for (auto _ : state) {
    const auto& frame = c.drive.frames[frames[next]];
    const auto result = pipeline.process(frame.cloud, frame.world_T_lidar, frame.record.stamp_s, frame.image, c.drive.info.calibration.camera);
    forest += result.times.forest_ms;
    crf += result.times.crf_ms;
    map += result.times.map_ms;
    elevation += result.times.elevation_ms;
    camera_ms += result.times.camera_ms;
    benchmark::DoNotOptimize(result.observation.cells.data());
    next = (next + 1) % frames.size();
  }
  const double n = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["forest_ms"] = forest / n;
  state.counters["camera_ms"] = camera_ms / n;
  state.counters["crf_ms"] = crf / n;
  state.counters["map_ms"] = map / n;
  state.counters["elevation_ms"] = elevation / n;
}

void
BM_SpatioTemporalFrameLidarOnly(benchmark::State& state)
{
  spatioTemporalFrame(state, false);
}
BENCHMARK(BM_SpatioTemporalFrameLidarOnly)->Unit(benchmark::kMicrosecond);

void
BM_SpatioTemporalFrameWithCamera(benchmark::State& state)
{
  spatioTemporalFrame(state, true);
}
BENCHMARK(BM_SpatioTemporalFrameWithCamera)->Unit(benchmark::kMicrosecond);

/** A long drive: the bundled drive's frames repeated, each lap moved on by the lap's
 * displacement, so that the map keeps growing along a straight line of `range(0)` metres.
 * Reports the time per frame of the first and the last tenth of the drive (flat = growth by
 * doubling is amortized) and the map's size. */
void
BM_MapGrowthLongDrive(benchmark::State& state)
{
  const CampusDrive& c = campus();
  const double length_m = static_cast<double>(state.range(0));
  const Eigen::Vector3d lap = c.drive.frames.back().world_T_lidar.translation() - c.drive.frames.front().world_T_lidar.translation();
  const double lap_m = lap.head<2>().norm();
  const std::size_t laps = static_cast<std::size_t>(std::ceil(length_m / lap_m));
  // Turned so that the drive runs along x: the map's rectangle stays a strip, as along a road.
  const Eigen::Isometry3d along_x(Eigen::AngleAxisd(-std::atan2(lap.y(), lap.x()), Eigen::Vector3d::UnitZ()));
  TerrainClassifier classifier(c.lidar_forest);
  classifier.setSpatialModel(c.spatial);
  double first = 0.0, last = 0.0, cells = 0.0, bytes = 0.0;
  for (auto _ : state) {
    SpatioTemporalPipeline pipeline(c.config, classifier);
    const std::size_t total = laps * c.drive.frames.size();
    std::size_t index = 0;
    for (std::size_t l = 0; l < laps; ++l)
      for (const auto& frame : c.drive.frames) {
        Eigen::Isometry3d pose = along_x * frame.world_T_lidar;
        pose.translation().x() += static_cast<double>(l) * lap_m;
        const auto result = pipeline.process(frame.cloud, pose, 0.0);
        if (index < total / 10)
          first += result.times.total();
        else if (index >= total - total / 10)
          last += result.times.total();
        ++index;
      }
    first /= static_cast<double>(total / 10);
    last /= static_cast<double>(total / 10);
    cells = pipeline.map().cellCount();
    bytes = static_cast<double>(pipeline.map().bytesPerCell());
    pipeline.map().shrinkToFit();
    state.counters["cells_after_shrink"] = pipeline.map().cellCount();
  }
  state.counters["first_tenth_ms_per_frame"] = first;
  state.counters["last_tenth_ms_per_frame"] = last;
  state.counters["map_cells"] = cells;
  state.counters["bytes_per_cell"] = bytes;
  state.counters["map_MB"] = cells * bytes / 1e6;
  state.counters["laps"] = static_cast<double>(laps);
}
BENCHMARK(BM_MapGrowthLongDrive)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
