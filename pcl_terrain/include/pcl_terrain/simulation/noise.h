// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstdint>

namespace pcl_terrain::simulation {

/** \brief A deterministic hash of integers to [0, 1): the noise source of textures and relief.
 * \details Inline: the renderer calls it several times per pixel.
 * \ingroup simulation */
inline float
hashUnit(std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  // Three rounds of a murmur-style finaliser over the mixed inputs.
  std::uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

/** \brief The integer lattice cell of a coordinate, floor(value), as a hash input.
 * \ingroup simulation */
inline std::uint32_t
latticeIndex(float value)
{
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(value)));
}

/** \brief Smooth value noise in [0, 1] on the unit lattice (smoothstep-interpolated hashUnit).
 * \ingroup simulation */
float
valueNoise(float x, float y, std::uint32_t salt);

} // namespace pcl_terrain::simulation
