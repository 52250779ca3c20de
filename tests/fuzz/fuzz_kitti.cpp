// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// KITTI `.bin` scans with their `.label` files through io::readCloud. The input is the scan, then
// optionally the separator and the labels.
#include "fuzz_input.h"

#include <pcl_terrain/io/cloud_reader.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string input = pcl_terrain_fuzz::asText(data, size);
  const auto [scan, labels] = pcl_terrain_fuzz::splitInput(input, "\n--- labels ---\n");
  pcl_terrain::io::CloudReadOptions options;
  options.label_map = "semantickitti";
  options.label_file = pcl_terrain_fuzz::writeScratchFile("scan.label", labels);
  const std::string path = pcl_terrain_fuzz::writeScratchFile("scan.bin", scan);
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::readCloud(path, options); });
}
