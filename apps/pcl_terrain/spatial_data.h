// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Labelled grids as CRF tiles, for `train --spatial` and `evaluate --spatial`.

#include <pcl_terrain/crf/spatial_model.h>
#include <pcl_terrain/io/training_data.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/** \brief How labelled grids become CRF tiles. */
struct SpatialDataOptions {
  int tile_cells{25};              ///< side of the square tiles, cells (0: whole grids)
  std::string appearance{"lidar"}; ///< appearance of Eq. 5.1: lidar or mean_rgb
  int neighbourhood{8};            ///< 4 or 8
};

/** \brief Adds --tile-cells, --appearance and --neighbourhood to a subcommand. */
void
addSpatialDataOptions(CLI::App* command, SpatialDataOptions& options);

/** \brief LiDAR samples of the inputs (one group per grid), and with the mean_rgb appearance the
 * mean colours of the same grids' camera patches. */
struct SpatialSamples {
  SampleSet lidar;
  SampleSet rgb; ///< empty unless the appearance is mean_rgb
  std::size_t failed{0};
};

/** \brief Loads the samples of `inputs` for the CRF, with progress (data.features is ignored:
 * the forest takes the LiDAR features; tiles are cut from whole grids, so data.tile_size_m must be 0).
 * \throws CLI::ValidationError for --tile-size; as io::loadTrainingData() */
SpatialSamples
loadSpatialSamples(const std::vector<std::string>& inputs, io::TrainingDataOptions data, const SpatialDataOptions& options);

/** \brief The tiles of loaded samples, the grid shape taken from the pipeline config. */
std::vector<crf::CellTile>
spatialTiles(const SpatialSamples& samples, const io::TrainingDataOptions& data, const SpatialDataOptions& options, int tile_cells);

} // namespace pcl_terrain::apps
