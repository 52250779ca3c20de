// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/simulation/noise.h>

namespace pcl_terrain::simulation {

float
valueNoise(float x, float y, std::uint32_t salt)
{
  const float fx = std::floor(x), fy = std::floor(y);
  const std::uint32_t ix = latticeIndex(x), iy = latticeIndex(y);
  const float u = x - fx, v = y - fy;
  const float su = u * u * (3.0f - 2.0f * u), sv = v * v * (3.0f - 2.0f * v);
  const float a = hashUnit(ix, iy, salt), b = hashUnit(ix + 1, iy, salt);
  const float c = hashUnit(ix, iy + 1, salt), d = hashUnit(ix + 1, iy + 1, salt);
  return (a + (b - a) * su) * (1.0f - sv) + (c + (d - c) * su) * sv;
}

} // namespace pcl_terrain::simulation
