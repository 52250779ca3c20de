// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>

#include <string>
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

/** \brief majorityCellLabels() in another class list: each cell's majority class, named by
 * `point_class_names`, as its index in `classes`, or no_class where it is not among them.
 * \details For comparing a model's predictions (indices into its classes) with ground truth
 * labelled in a data set's own classes (e.g. a drive with `obstacle`, a model without it).
 * \param[in] point_class_names the classes of point_labels
 * \param[in] classes the class list to express the result in
 * \throws InvalidInput as majorityCellLabels()
 * \ingroup grid
 */
std::vector<int>
majorityCellLabels(const TerrainGrid& grid,
                   const std::vector<int>& point_labels,
                   const std::vector<std::string>& point_class_names,
                   const std::vector<std::string>& classes);

/** \brief The inverse of majorityCellLabels(): every point of the grid's source cloud labelled
 * with the class of its cell (e.g. a classifier's prediction), no_class for points in no cell.
 * \param[in] grid the grid the cell labels belong to
 * \param[in] cell_labels one class index (or no_class) per cell
 * \return grid.sourceCloudSize() labels
 * \throws InvalidInput if cell_labels are not one per cell
 * \ingroup grid */
std::vector<int>
pointLabelsFromCells(const TerrainGrid& grid, const std::vector<int>& cell_labels);

} // namespace pcl_terrain
