// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/simulation/lidar_simulator.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_terrain_test {

/** A LiDAR with two scan patterns like the FX6's: the regular grid and its rows mirrored. */
inline pcl_terrain::simulation::LidarModel
twoPatternLidar()
{
  pcl_terrain::simulation::LidarModel model = pcl_terrain::simulation::LidarModel::angularGrid();
  std::vector<Eigen::Vector3f> mirrored(model.directions.size());
  for (int row = 0; row < model.rows; ++row)
    for (int col = 0; col < model.columns; ++col)
      mirrored[static_cast<std::size_t>(row * model.columns + col)] =
          model.directions[static_cast<std::size_t>((model.rows - 1 - row) * model.columns + col)];
  model.extra_patterns = {mirrored};
  return model;
}

} // namespace pcl_terrain_test
