// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Pipeline configuration YAML (io::parsePipelineConfig, the reader of `-c config.yaml`).
#include "fuzz_input.h"

#include <pcl_terrain/io/pipeline_config_io.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text = pcl_terrain_fuzz::asText(data, size);
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::parsePipelineConfig(text, "fuzz.yaml"); });
}
