// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/crf/grid_crf.h>
#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/training/training_data.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_terrain::training {

/** \brief How labelled grids become CRF tiles (§5.3, §5.4).
 * \ingroup training
 */
struct SpatialDataOptions {
  int tile_cells{25};                                           ///< side of the square tiles, cells (0: whole grids)
  crf::Appearance appearance{crf::Appearance::lidar};           ///< appearance vectors of Eq. 5.1
  crf::Neighbourhood neighbourhood{crf::Neighbourhood::eight};  ///< 4 or 8 neighbours per cell
};

/** \brief The LiDAR samples of some inputs, one group per grid, and with the mean_rgb appearance
 * the mean colours of the same grids' camera patches.
 * \ingroup training
 */
struct SpatialSamples {
  SampleSet lidar;
  SampleSet rgb;          ///< empty unless the appearance is mean_rgb
  std::size_t failed{0};  ///< inputs that failed and were skipped (reported through the callback)
};

/** \brief Loads the samples of `inputs` for the CRF.
 * \details `data.features` is ignored: the forest takes the LiDAR features. With the mean_rgb
 * appearance the inputs are read a second time for the mean colours, of the classes the LiDAR
 * samples have. Progress goes to `report` as for loadTrainingData(), LiDAR pass first.
 * \param[in] data how to read the inputs; tiles are cut from whole grids, so data.tile_size_m
 * must be 0
 * \throws InvalidParameter if data.tile_size_m > 0
 * \throws InvalidInput as loadTrainingData()
 * \code
 * pcl_terrain::training::SpatialDataOptions spatial;          // 25 × 25 tiles, LiDAR appearance
 * const auto samples = pcl_terrain::training::loadSpatialSamples({"drive_dir"}, {}, spatial);
 * const auto tiles = pcl_terrain::training::spatialTiles(samples, {}, spatial, spatial.tile_cells);
 * \endcode
 * \ingroup training
 */
SpatialSamples
loadSpatialSamples(const std::vector<std::string>& inputs,
                   TrainingDataOptions data,
                   const SpatialDataOptions& options,
                   const InputReport& report = InputReport());

/** \brief The CRF tiles of loaded samples (crf::tilesFromSamples()), the grid shape taken from
 * the pipeline config of `data` (defaults when data.config_file is empty).
 * \param[in] tile_cells side of the tiles, cells; 0 = whole grids (e.g. test grids)
 * \throws IoError, InvalidInput for a pipeline config that cannot be read
 * \throws InvalidParameter as crf::tilesFromSamples()
 * \ingroup training
 */
std::vector<crf::CellTile>
spatialTiles(const SpatialSamples& samples, const TrainingDataOptions& data, const SpatialDataOptions& options, int tile_cells);

} // namespace pcl_terrain::training
