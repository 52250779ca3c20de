// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl_terrain {

/** \brief What one frame tells the particle filter (§6.5.1): the centres of its labelled grid
 * cells, of its occupied cells and of its object-labelled cells, in the robot frame.
 * \details Columns are (x forward, y left) in metres in the frame whose pose the particles
 * estimate (the robot frame, whose odometry drives the motion model). A particle at pose s
 * projects a column c onto the map at s ⊕ c, and the map cell under that point is i(j) of
 * Eq. 6.8–6.10. Any of the three sets may be empty.
 * \ingroup localization
 */
struct LocalizationObservation {
  Eigen::Matrix2Xf terrain_cells;   ///< I_t: centres of the cells with a terrain label
  std::vector<int> terrain_labels;  ///< y_j, a map class index per terrain cell
  Eigen::Matrix2Xf occupied_cells;  ///< I_h: centres of the cells whose height exceeds τ
  Eigen::Matrix2Xf object_cells;    ///< centres of the cells with an object label (§6.6)
  std::vector<int> object_labels;   ///< an object class index per object cell
};

/** \brief Builds a frame's observation from its terrain grid and cell labels.
 * \details A cell enters I_t when it has a label and is not an obstacle, I_h when the grid marks
 * it as an obstacle (height > τ, §4.3), and the object set when it has an object label. Its
 * centre is taken from the ground frame into the robot frame by `robot_T_ground` and dropped
 * onto the robot's xy plane.
 * \param[in] grid the frame's grid
 * \param[in] labels a terrain class index per grid cell, pcl_terrain::no_class for none
 * \param[in] robot_T_ground the grid's ground frame in the robot frame
 * \param[in] object_labels an object class index per grid cell, or empty for none
 * \throws InvalidInput for labels or object_labels of another size than the grid, or a
 * non-finite transform
 * \ingroup localization
 */
LocalizationObservation
makeLocalizationObservation(const TerrainGrid& grid,
                            const std::vector<int>& labels,
                            const Eigen::Isometry3d& robot_T_ground,
                            const std::vector<int>& object_labels = {});

} // namespace pcl_terrain
