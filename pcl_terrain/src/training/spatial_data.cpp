// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/pipeline_config_io.h>
#include <pcl_terrain/training/spatial_data.h>

namespace pcl_terrain::training {

SpatialSamples
loadSpatialSamples(const std::vector<std::string>& inputs,
                   TrainingDataOptions data,
                   const SpatialDataOptions& options,
                   const InputReport& report)
{
  if (data.tile_size_m > 0.0f)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::training::loadSpatialSamples] tile_size_m = "
                                            << data.tile_size_m << "; expected 0: the CRF needs whole grids (tile_cells cuts them)");
  SpatialSamples samples;
  const InputReport counting_report = [&](const std::string& input, int count, const std::string& error) {
    if (!error.empty())
      ++samples.failed;
    if (report)
      report(input, count, error);
  };
  data.features = lidar_feature_set;
  samples.lidar = loadTrainingData(inputs, data, counting_report);
  if (options.appearance == crf::Appearance::mean_rgb) {
    data.features = crf::appearanceName(crf::Appearance::mean_rgb);
    data.classes = samples.lidar.schema.class_names;
    samples.rgb = loadTrainingData(inputs, data, counting_report);
  }
  return samples;
}

std::vector<crf::CellTile>
spatialTiles(const SpatialSamples& samples, const TrainingDataOptions& data, const SpatialDataOptions& options, int tile_cells)
{
  const PipelineConfig config = data.config_file.empty() ? PipelineConfig() : io::loadPipelineConfig(data.config_file);
  return crf::tilesFromSamples(samples.lidar, config.grid.geometry.rows(), config.grid.geometry.cols(), tile_cells,
                               options.appearance, options.appearance == crf::Appearance::mean_rgb ? &samples.rgb : nullptr,
                               options.neighbourhood);
}

} // namespace pcl_terrain::training
