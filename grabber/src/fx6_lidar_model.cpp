// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause

#include <pcl_terrain/grabber/fx6_lidar_model.h>

namespace pcl_terrain::fx6 {

simulation::LidarModel
simulatedLidarModel(const ScanGeometry& geometry)
{
  simulation::LidarModel model;
  model.rows = static_cast<int>(rows);
  model.columns = static_cast<int>(columns);
  const auto directions = [&](unsigned frame_index) {
    const ScanPattern pattern(geometry, frame_index, geometry.synthesizeXyRecords(frame_index));
    std::vector<Eigen::Vector3f> by_cell(pixel_count, Eigen::Vector3f::UnitX());
    for (std::size_t i = 0; i < pattern.cells().size(); ++i)
      by_cell[pattern.cells()[i]] = pattern.directions()[i].normalized();
    return by_cell;
  };
  model.directions = directions(0);
  model.extra_patterns = {directions(1)};
  return model;
}

} // namespace pcl_terrain::fx6
