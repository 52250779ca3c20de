// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Grids small enough to compute expectations by hand, shared by the unit tests.

#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <pcl/point_types.h>

#include <vector>

namespace pcl_terrain_test {

/** \brief A 1 × 3 grid of 1 m cells, x ∈ [0, 1), y ∈ [−1.5, 1.5), cell centres (0.5, −1),
 * (0.5, 0), (0.5, 1), built from one point (0.5, y, 0) per entry of `ys` (point i is index i):
 * y = −1, 0, 1 fall into cells 0, 1, 2. */
inline pcl_terrain::TerrainGrid
rowOfThreeCells(const std::vector<float>& ys)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  for (const float y : ys)
    cloud->push_back(pcl::PointXYZI(0.5f, y, 0.0f, 1.0f));
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setGeometry({0.0f, 1.0f, -1.5f, 1.5f, 1.0f});
  builder.setInputCloud(cloud);
  pcl_terrain::TerrainGrid grid;
  builder.compute(grid);
  return grid;
}

} // namespace pcl_terrain_test
