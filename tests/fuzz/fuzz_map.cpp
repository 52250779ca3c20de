// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// A map directory (io::loadTerrainMap: map.yaml and its GeoTIFF layers). The input is the files
// of map_files in that order, separated by map_file_separator (pack_map.sh packs a saved map so);
// files the input does not reach are absent from the directory.
#include "fuzz_input.h"

#include <pcl_terrain/io/map_io.h>

#include <array>
#include <filesystem>

namespace {

constexpr std::array<const char*, 7> map_files = {"map.yaml",        "terrain.tif",         "objects.tif", "height.tif",
                                                  "height_variance.tif", "observations.tif", "stamps.tif"};
constexpr std::string_view map_file_separator = "\n--- next file ---\n";
// A map of up to 2^16 cells: the layers' truncation check then bounds every allocation by the
// input's size, while the default 2^26 would let map.yaml alone ask for a map of 2^26 cells.
constexpr std::size_t max_fuzz_cells = std::size_t{1} << 16;

} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input = pcl_terrain_fuzz::asText(data, size);
  const std::vector<std::string_view> files = pcl_terrain_fuzz::splitInputs(input, map_file_separator);
  for (std::size_t i = 0; i < map_files.size(); ++i) {
    if (i < files.size())
      pcl_terrain_fuzz::writeScratchFile(map_files[i], files[i]);
    else
      std::filesystem::remove(pcl_terrain_fuzz::scratchDirectory() / map_files[i]);
  }
  const std::string directory = pcl_terrain_fuzz::scratchDirectory().string();
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::loadTerrainMap(directory, {}, max_fuzz_cells); });
}
