// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "spatial_data.h"

#include "training_options.h"

#include <pcl_terrain/io/pipeline_config_io.h>

namespace pcl_terrain::apps {

void
addSpatialDataOptions(CLI::App* command, SpatialDataOptions& options)
{
  command->add_option("--tile-cells", options.tile_cells,
                      "Side of the square tiles the grids are cut into, cells (0: whole grids); the folds split whole tiles")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  command->add_option("--appearance", options.appearance,
                      "Appearance of Eq. 5.1: lidar (I_mean, I_median, h_max) or mean_rgb (camera cells only, drives with images)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lidar", "mean_rgb"}));
  command->add_option("--neighbourhood", options.neighbourhood, "4 or 8 neighbours per cell")
      ->capture_default_str()
      ->check(CLI::IsMember({4, 8}));
}

SpatialSamples
loadSpatialSamples(const std::vector<std::string>& inputs, io::TrainingDataOptions data, const SpatialDataOptions& options)
{
  if (data.tile_size_m > 0.0f)
    throw CLI::ValidationError("--tile-size", "the CRF needs whole grids; use --tile-cells to cut them into tiles");
  SpatialSamples samples;
  data.features = io::lidar_feature_set;
  samples.lidar = loadSamplesWithProgress(inputs, data, samples.failed);
  if (crf::appearanceFromName(options.appearance) == crf::Appearance::mean_rgb) {
    data.features = "mean_rgb";
    data.classes = samples.lidar.schema.class_names;
    std::size_t failed = 0;
    samples.rgb = loadSamplesWithProgress(inputs, data, failed);
    samples.failed += failed;
  }
  return samples;
}

std::vector<crf::CellTile>
spatialTiles(const SpatialSamples& samples, const io::TrainingDataOptions& data, const SpatialDataOptions& options, int tile_cells)
{
  const PipelineConfig config = data.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(data.config_file);
  const crf::Appearance appearance = crf::appearanceFromName(options.appearance);
  return crf::tilesFromSamples(samples.lidar, config.grid.geometry.rows(), config.grid.geometry.cols(), tile_cells,
                               appearance, appearance == crf::Appearance::mean_rgb ? &samples.rgb : nullptr,
                               static_cast<crf::Neighbourhood>(options.neighbourhood));
}

} // namespace pcl_terrain::apps
