// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Polygons for the tests and the benchmark of isSimplePolygon, and the quadratic definition it
// replaced, as their oracle and baseline.

#include <pcl_terrain/common/polygon.h>

#include <cmath>
#include <cstddef>
#include <random>

namespace pcl_terrain_test {

/** The definition, pair by pair: the oracle of the sweep. */
inline bool
bruteForceSimple(const pcl_terrain::Polygon2f& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
    return false;
  float area = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
    area += pcl_terrain::cross2d(polygon[i], polygon[(i + 1) % n]);
  if (std::abs(area) < 1e-9f)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j])
        return false;
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent &&
          pcl_terrain::segmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
        return false;
    }
  return true;
}

/** A star-shaped polygon around the origin: simple by construction. */
inline pcl_terrain::Polygon2f
starPolygon(std::size_t n, std::mt19937& rng)
{
  std::uniform_real_distribution<float> radius(1.0f, 2.0f);
  pcl_terrain::Polygon2f polygon;
  for (std::size_t i = 0; i < n; ++i) {
    const float angle = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
    const float r = radius(rng);
    polygon.emplace_back(r * std::cos(angle), r * std::sin(angle));
  }
  return polygon;
}

/** A comb of `teeth` long thin teeth: most edges are long and near each other, the worst case
 * for bucketing edges in a grid. */
inline pcl_terrain::Polygon2f
combPolygon(int teeth)
{
  pcl_terrain::Polygon2f polygon;
  for (int t = 0; t < teeth; ++t) {
    const auto x = static_cast<float>(2 * t);
    polygon.emplace_back(x, 0.0f);
    polygon.emplace_back(x, 100.0f);
    polygon.emplace_back(x + 1.0f, 100.0f);
    polygon.emplace_back(x + 1.0f, 1.0f);
  }
  polygon.emplace_back(static_cast<float>(2 * teeth), 1.0f);
  polygon.emplace_back(static_cast<float>(2 * teeth), -1.0f);
  polygon.emplace_back(0.0f, -1.0f);
  return polygon;
}

} // namespace pcl_terrain_test
