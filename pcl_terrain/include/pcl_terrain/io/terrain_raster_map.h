// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/io/drive.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief A drive's true terrain raster as a TerrainMap over the raster's extent: each cell holds
 * the class under its centre with probability 1, in the numbering of `class_names` (a model's).
 * \details Raster classes that are not in `class_names` (such as `obstacle`) and cells without a
 * label are left without data, so that TerrainSegments of this map are the connected regions of
 * the terrain a model can name (§6.7).
 * \param[in] raster the true terrain (world frame)
 * \param[in] class_names the map's classes
 * \param[in] resolution_m the map's cell side, metres (0.2, as the maps of §6.3)
 * \throws InvalidParameter for a non-positive resolution or no class names
 * \throws InvalidInput for a raster that shares no class with `class_names`
 * \ingroup io
 */
TerrainMap
terrainMapOfRaster(const TerrainRaster& raster, const std::vector<std::string>& class_names, double resolution_m = 0.2);

} // namespace pcl_terrain::io
