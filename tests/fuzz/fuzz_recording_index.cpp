// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// A recording's index (fx6::readRecordingInfo: recording.yaml, read by `replay` and the replay grabber).
#include "fuzz_input.h"

#include <pcl_terrain/grabber/recording.h>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  pcl_terrain_fuzz::writeScratchFile("recording.yaml", pcl_terrain_fuzz::asText(data, size));
  const std::string directory = pcl_terrain_fuzz::scratchDirectory().string();
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::fx6::readRecordingInfo(directory); });
}
