// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// A drive's header and frame table (io::readDriveInfo: drive.yaml + frames.csv). The input is
// drive.yaml, the separator, then frames.csv.
#include "fuzz_input.h"

#include <pcl_terrain/io/drive.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input = pcl_terrain_fuzz::asText(data, size);
  const auto [drive_yaml, frames_csv] = pcl_terrain_fuzz::splitInput(input, "\n--- frames.csv ---\n");
  pcl_terrain_fuzz::writeScratchFile("drive.yaml", drive_yaml);
  pcl_terrain_fuzz::writeScratchFile("frames.csv", frames_csv);
  const std::string directory = pcl_terrain_fuzz::scratchDirectory().string();
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::readDriveInfo(directory); });
}
