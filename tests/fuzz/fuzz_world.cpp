// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Simulation world YAML (io::parseWorld, the reader of `simulate` and the drives' world.yaml).
#include "fuzz_input.h"

#include <pcl_terrain/io/world_reader.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text = pcl_terrain_fuzz::asText(data, size);
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::parseWorld(text, "fuzz.yaml"); });
}
