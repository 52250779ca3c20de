// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Model files (io::modelFromBytes). The checksum is recomputed over each input, as a damaged file
// with a matching checksum is what gets past it: otherwise nearly every mutation would stop there.
#include "fuzz_input.h"

#include <pcl_terrain/io/model_io.h>

#include <cstring>

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::string bytes = pcl_terrain_fuzz::asText(data, size);
  if (bytes.size() >= sizeof(std::uint64_t)) {
    const std::size_t body = bytes.size() - sizeof(std::uint64_t);
    const std::uint64_t checksum = pcl_terrain::io::modelChecksum(bytes.data(), body);
    std::memcpy(bytes.data() + body, &checksum, sizeof checksum);
  }
  return pcl_terrain_fuzz::refuseOnlyWithError([&] { pcl_terrain::io::modelFromBytes(bytes, "fuzz.model"); });
}
