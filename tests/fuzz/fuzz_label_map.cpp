// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Label-map YAML (io::LabelMap::fromString, the reader of `--labels FILE`).
#include "fuzz_input.h"

#include <pcl_terrain/io/label_map.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text = pcl_terrain_fuzz::asText(data, size);
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::LabelMap::fromString(text, "fuzz.yaml"); });
}
