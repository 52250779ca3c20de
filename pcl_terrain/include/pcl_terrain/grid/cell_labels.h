// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>

#include <vector>

namespace pcl_terrain {

/** \brief The ground-truth class of every cell: the majority class of its labelled points.
 * \details Points labelled no_class are not counted; a cell without labelled points gets
 * no_class. Ties go to the lower class index, so the result is deterministic.
 * \param[in] grid the grid (point indices address point_labels)
 * \param[in] point_labels a class index in [0, class_count) or no_class per point of the cloud
 * the grid was built from
 * \param[in] class_count number of classes
 * \return one class index (or no_class) per cell, grid.size() entries
 * \throws InvalidInput if a cell's point has no label entry or a label is out of range
 * \ingroup grid
 */
std::vector<int>
majorityCellLabels(const TerrainGrid& grid, const std::vector<int>& point_labels, int class_count);

} // namespace pcl_terrain
