// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grabber/fx6_scan_geometry.h>
#include <pcl_terrain/simulation/lidar_simulator.h>

namespace pcl_terrain::fx6 {

/** \brief The FX6 as the simulator's LiDAR: its 29 × 59 beam directions in laser3d from the
 * mirror model, XY pattern 0 and pattern 1, which the sensor alternates frame by frame (§3.2.2).
 * \details Cells that a pattern does not reach point along +x.
 * \code
 * simulation::DriveSimulationParameters parameters;
 * parameters.lidar = fx6::simulatedLidarModel();
 * \endcode
 * \param[in] geometry the mirror model (the default sensor's unless given)
 * \ingroup grabber
 */
simulation::LidarModel
simulatedLidarModel(const ScanGeometry& geometry = ScanGeometry());

} // namespace pcl_terrain::fx6
