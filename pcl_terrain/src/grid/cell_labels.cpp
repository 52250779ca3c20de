// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>

#include <algorithm>

namespace pcl_terrain {

std::vector<int>
majorityCellLabels(const TerrainGrid& grid, const std::vector<int>& point_labels, int class_count)
{
  std::vector<int> cell_labels(static_cast<std::size_t>(grid.size()), no_class);
  std::vector<int> votes(static_cast<std::size_t>(std::max(class_count, 0)));
  for (int cell = 0; cell < grid.size(); ++cell) {
    std::fill(votes.begin(), votes.end(), 0);
    for (const auto index : grid.pointIndices(cell)) {
      if (index < 0 || static_cast<std::size_t>(index) >= point_labels.size())
        PCL_TERRAIN_THROW(InvalidInput, "cell " << cell << " has point " << index << " but there are "
                                                << point_labels.size() << " point labels");
      const int label = point_labels[static_cast<std::size_t>(index)];
      if (label == no_class)
        continue;
      if (label < 0 || label >= class_count)
        PCL_TERRAIN_THROW(InvalidInput, "point " << index << " has label " << label << "; expected "
                                                 << no_class << " or a class in [0, " << class_count << ")");
      ++votes[static_cast<std::size_t>(label)];
    }
    const auto best = std::max_element(votes.begin(), votes.end());
    if (best != votes.end() && *best > 0)
      cell_labels[static_cast<std::size_t>(cell)] = static_cast<int>(best - votes.begin());
  }
  return cell_labels;
}

std::vector<int>
majorityCellLabels(const TerrainGrid& grid,
                   const std::vector<int>& point_labels,
                   const std::vector<std::string>& point_class_names,
                   const std::vector<std::string>& classes)
{
  const std::vector<int> truth = majorityCellLabels(grid, point_labels, static_cast<int>(point_class_names.size()));
  std::vector<int> cells(truth.size(), no_class);
  for (std::size_t c = 0; c < truth.size(); ++c)
    if (truth[c] != no_class) {
      const auto it = std::find(classes.begin(), classes.end(), point_class_names[static_cast<std::size_t>(truth[c])]);
      if (it != classes.end())
        cells[c] = static_cast<int>(it - classes.begin());
    }
  return cells;
}

std::vector<int>
pointLabelsFromCells(const TerrainGrid& grid, const std::vector<int>& cell_labels)
{
  if (cell_labels.size() != static_cast<std::size_t>(grid.size()))
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::pointLabelsFromCells] " << cell_labels.size()
                                        << " cell labels for a grid of " << grid.size() << " cells; expected one per cell");
  std::vector<int> point_labels(grid.sourceCloudSize(), no_class);
  for (int cell = 0; cell < grid.size(); ++cell)
    for (const auto index : grid.pointIndices(cell))
      point_labels[static_cast<std::size_t>(index)] = cell_labels[static_cast<std::size_t>(cell)];
  return point_labels;
}

} // namespace pcl_terrain
