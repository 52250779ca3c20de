// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
//
// Terrain grid + the 11 LiDAR features of Eq. 4.4 (§4.3, §4.3.3; Tab. 4.5: 1.5 ms per frame in
// the dissertation) on the filtered frame with its tracked ground plane. PCL has no counterpart
// of this stage, so there is no stock side; before timing, the grid's storage is checked against
// a brute-force assignment and every non-empty cell against its feature row.

#include <benchmark_inputs.h>

#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace {

using pcl_terrain::GridGeometry;
using pcl_terrain::LidarCellFeatures;
using pcl_terrain::TerrainGrid;
using pcl_terrain_test::StagedFrame;

// The FX6 grid of §4.6 (x ∈ [0, 8) ahead, y ∈ [−4, 4), 20 cm); for KITTI's 360° scan a square
// of 40 m around the sensor, 20 cm cells (200 × 200).
GridGeometry
geometryFor(const StagedFrame& frame)
{
  if (frame.name == "kitti")
    return {-20.0f, 20.0f, -20.0f, 20.0f, 0.2f};
  return {};
}

struct GridStage {
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI> extractor;

  explicit GridStage(const StagedFrame& frame)
  {
    builder.setGeometry(geometryFor(frame));
    builder.setInputCloud(frame.valid);
    builder.setIndices(frame.kept);
    builder.setGroundTransform(frame.ground.ground_T_sensor);
    extractor.setInputCloud(frame.valid);
  }
};

void
checkOutput(const StagedFrame& frame)
{
  GridStage stage(frame);
  TerrainGrid grid;
  stage.builder.compute(grid);
  stage.extractor.setTerrainGrid(grid);
  LidarCellFeatures features;
  stage.extractor.compute(features);

  // Brute force: the cell of every kept point by the definition.
  const GridGeometry geometry = geometryFor(frame);
  const Eigen::Isometry3f& ground_T_sensor = frame.ground.ground_T_sensor;
  std::vector<int> counts(static_cast<std::size_t>(grid.size()), 0);
  for (const auto index : *frame.kept) {
    const Eigen::Vector3f g =
        ground_T_sensor.linear() * (*frame.valid)[index].getVector3fMap() + ground_T_sensor.translation();
    const float row = std::floor((g.x() - geometry.x_min) / geometry.cell_size);
    const float col = std::floor((g.y() - geometry.y_min) / geometry.cell_size);
    if (row >= 0.0f && col >= 0.0f && row < static_cast<float>(grid.rows()) && col < static_cast<float>(grid.cols()))
      ++counts[static_cast<std::size_t>(row) * grid.cols() + static_cast<std::size_t>(col)];
  }
  std::size_t row = 0, classifiable = 0;
  for (int cell = 0; cell < grid.size(); ++cell) {
    if (grid.pointCount(cell) != counts[cell])
      pcl_terrain_test::benchmarkFailure(frame.name + ": cell " + std::to_string(cell) + " holds " +
                                         std::to_string(grid.pointCount(cell)) + " points, brute force " +
                                         std::to_string(counts[cell]));
    if (counts[cell] == 0)
      continue;
    if (row >= features.cells.size() || features.cells[row] != cell ||
        features.values(static_cast<Eigen::Index>(row), 10) != static_cast<float>(counts[cell]))
      pcl_terrain_test::benchmarkFailure(frame.name + ": no feature row for cell " + std::to_string(cell));
    ++row;
    classifiable += grid.isClassifiable(cell) ? 1 : 0;
  }
  if (row != features.cells.size() || classifiable == 0)
    pcl_terrain_test::benchmarkFailure(frame.name + ": " + std::to_string(features.cells.size()) +
                                       " feature rows, " + std::to_string(classifiable) + " classifiable cells");
}

void
registerFrame(const StagedFrame& frame)
{
  checkOutput(frame);
  const auto points = static_cast<std::int64_t>(frame.kept->size());

  pcl_terrain_test::registerStage("grid/" + frame.name + "/ours_grid_and_features", points, [&frame] {
    return [stage = GridStage(frame), grid = TerrainGrid(), features = LidarCellFeatures()]() mutable {
      stage.builder.compute(grid);
      stage.extractor.setTerrainGrid(grid);
      stage.extractor.compute(features);
      return features.values.data();
    };
  });
  pcl_terrain_test::registerStage("grid/" + frame.name + "/ours_grid", points, [&frame] {
    return [stage = GridStage(frame), grid = TerrainGrid()]() mutable {
      stage.builder.compute(grid);
      return grid.pointsOutside();
    };
  });
  // Features alone, on a grid built once (the grid is not copied: the extractor holds it by
  // reference, so it lives in a shared_ptr the step keeps).
  pcl_terrain_test::registerStage("grid/" + frame.name + "/ours_features", points, [&frame] {
    GridStage stage(frame);
    auto grid = std::make_shared<TerrainGrid>();
    stage.builder.compute(*grid);
    stage.extractor.setTerrainGrid(*grid);
    return [stage, grid, features = LidarCellFeatures()]() mutable {
      stage.extractor.compute(features);
      return features.values.data();
    };
  });
}

} // namespace

int
main(int argc, char** argv)
{
  return pcl_terrain_test::runStageBenchmarks(argc, argv, registerFrame);
}
