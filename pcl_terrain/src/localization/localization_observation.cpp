// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/localization/localization_observation.h>

#include <vector>

namespace pcl_terrain {

namespace {

void
requireOneLabelPerCell(const std::vector<int>& labels, const TerrainGrid& grid, const char* name)
{
  if (static_cast<int>(labels.size()) != grid.size())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::makeLocalizationObservation] " << name << " has " << labels.size()
                                        << " entries; expected one per grid cell (" << grid.size() << ")");
}

Eigen::Matrix2Xf
toColumns(const std::vector<float>& xy)
{
  return Eigen::Map<const Eigen::Matrix2Xf>(xy.data(), 2, static_cast<Eigen::Index>(xy.size() / 2));
}

} // namespace

LocalizationObservation
makeLocalizationObservation(const TerrainGrid& grid,
                            const std::vector<int>& labels,
                            const Eigen::Isometry3d& robot_T_ground,
                            const std::vector<int>& object_labels)
{
  requireOneLabelPerCell(labels, grid, "labels");
  if (!object_labels.empty())
    requireOneLabelPerCell(object_labels, grid, "object_labels");
  if (!robot_T_ground.matrix().allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::makeLocalizationObservation] robot_T_ground is not finite");

  const Eigen::Isometry3f robot_T_ground_f = robot_T_ground.cast<float>();
  LocalizationObservation observation;
  std::vector<float> terrain, occupied, objects; // x, y interleaved
  for (int cell = 0; cell < grid.size(); ++cell) {
    const Eigen::Vector2f centre = (robot_T_ground_f * grid.cellCentre(cell)).head<2>();
    if (grid.isObstacle(cell))
      occupied.insert(occupied.end(), {centre.x(), centre.y()});
    else if (labels[static_cast<std::size_t>(cell)] != no_class) {
      terrain.insert(terrain.end(), {centre.x(), centre.y()});
      observation.terrain_labels.push_back(labels[static_cast<std::size_t>(cell)]);
    }
    if (!object_labels.empty() && object_labels[static_cast<std::size_t>(cell)] != no_class) {
      objects.insert(objects.end(), {centre.x(), centre.y()});
      observation.object_labels.push_back(object_labels[static_cast<std::size_t>(cell)]);
    }
  }
  observation.terrain_cells = toColumns(terrain);
  observation.occupied_cells = toColumns(occupied);
  observation.object_cells = toColumns(objects);
  return observation;
}

} // namespace pcl_terrain
