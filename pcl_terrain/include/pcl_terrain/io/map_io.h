// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/pipeline/pipeline_config.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::io {

/** \brief What saveTerrainMap() writes besides the map's layers. */
struct MapSaveOptions {
  /** \brief τ of the obstacle layer (h > τ is occupied), metres (ElevationFilterParameters). */
  float obstacle_height{0.15f};
  /** \brief The YAML text of the pipeline config that built the map (io::pipelineConfigToYaml()),
   * stored in map.yaml under `config`; empty: none. */
  std::string config_yaml;
};

/** \brief Saves a terrain map as a directory that opens without pcl_terrain (docs/formats.md,
 * "Map directory").
 * \details `map.yaml` (format version, frame, resolution, origin, size, classes with colours,
 * object classes, the layer files, τ and the config), the float layers as uncompressed GeoTIFFs
 * through GDAL (`terrain.tif`: K Float32 bands of p(y); `objects.tif`: M bands, only with object
 * classes; `height.tif`, `height_variance.tif`: Float32; `observations.tif`: UInt32;
 * `stamps.tif`: Float64; NaN = no data, rows north-up, geotransform in the map frame),
 * `classes.png` (most probable class in its colour, black without data), `elevation.png`
 * (h from 0 m blue to the highest cell red, black without data), and the obstacle layer as a ROS
 * map_server map (`obstacles.pgm` + `obstacles.yaml`: 0 occupied, 254 free, 205 unknown).
 * Every file is written atomically and map.yaml last, so an interrupted save leaves no map.yaml.
 * \param[in] directory created if missing
 * \throws IoError if the directory or a file cannot be written
 * \ingroup io
 */
void
saveTerrainMap(const TerrainMap& map, const std::string& directory, const MapSaveOptions& options = MapSaveOptions());

/** \brief Writes the terrain and elevation map as one colour PNG, as Fig. 6.6c draws it: each
 * cell in its most probable class's colour, obstacle cells (h > τ) red, black without data; north up.
 * \details For maps growing during a run and for figures; written atomically.
 * \param[in] obstacle_height τ, metres
 * \param[in] pixels_per_cell side of a cell in pixels, 1 to 16
 * \throws InvalidParameter for pixels_per_cell outside 1 to 16
 * \throws IoError if the file cannot be written
 * \ingroup io
 */
void
writeMapImage(const TerrainMap& map, const std::string& path, float obstacle_height, int pixels_per_cell = 1);

/** \brief Loads a map saved by saveTerrainMap(), exactly.
 * \param[in] directory the map directory
 * \param[in] expected_classes when not empty, the classes the map must have, in order (the
 * model's), so that a map is never read with another model's class numbers
 * \param[in] max_cells the largest map accepted (TerrainMapParameters::max_cells)
 * \throws IoError if map.yaml or a layer is missing or not a regular file (io::requireRegularFile())
 * \throws InvalidInput naming the file for a malformed map.yaml, an unsupported version, a
 * class list that differs from `expected_classes`, a size above max_cells, a layer that is
 * truncated (smaller than its pixels need), corrupt (GDAL cannot read it) or of another size,
 * band count or type than map.yaml says
 * \ingroup io
 */
TerrainMap
loadTerrainMap(const std::string& directory,
               const std::vector<std::string>& expected_classes = {},
               std::size_t max_cells = TerrainMapParameters().max_cells);

/** \brief The `config` text stored in a map's map.yaml (empty if none).
 * \throws as loadTerrainMap() for map.yaml
 * \ingroup io
 */
std::string
readMapConfig(const std::string& directory);

/** \brief The pipeline config a map was built with (readMapConfig(), parsed), e.g. for the τ of
 * its obstacle cells; nullopt for a map that stores none.
 * \throws as readMapConfig(), and as parsePipelineConfig() for a bad stored config, whose
 * messages then name map.yaml
 * \ingroup io
 */
std::optional<PipelineConfig>
readMapPipelineConfig(const std::string& directory);

} // namespace pcl_terrain::io
