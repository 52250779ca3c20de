// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// PCD files through io::readCloud, the reader of `grid`, `classify` and the drives.
#include "fuzz_input.h"

#include <pcl_terrain/io/cloud_reader.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = pcl_terrain_fuzz::writeScratchFile("cloud.pcd", pcl_terrain_fuzz::asText(data, size));
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::readCloud(path); });
}
