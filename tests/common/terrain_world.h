// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A synthetic terrain world for the localization tests and benchmarks: a class per position,
// a TerrainMap that knows it, and the observation an FX6-like grid would give at a pose.

#include <pcl_terrain/localization/localization_observation.h>
#include <pcl_terrain/localization/particle.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace pcl_terrain_test {

/** \brief The terrain class at a world position, or -1 for an obstacle. */
using ClassAt = std::function<int(double x, double y)>;

inline const std::vector<std::string>&
worldClasses()
{
  static const std::vector<std::string> names{"asphalt", "cobblestones", "grass", "gravel", "tiles"};
  return names;
}

/** \brief A map of `world` over [0, size_x_m) × [0, size_y_m) at 20 cm: p = `confidence` for the
 * class at the cell centre and the rest spread evenly; obstacle cells are 1 m high and hold the
 * uniform distribution. */
inline pcl_terrain::TerrainMap
makeWorldMap(const ClassAt& world, double size_x_m, double size_y_m, float confidence = 0.9f)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = worldClasses();
  const int classes = static_cast<int>(parameters.class_names.size());
  pcl_terrain::TerrainMap map(parameters, pcl_terrain::TerrainMap::Position(0.0, 0.0),
                              pcl_terrain::TerrainMap::Size(static_cast<int>(std::lround(size_x_m / 0.2)),
                                                            static_cast<int>(std::lround(size_y_m / 0.2))));
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int cell = it.linearIndex();
    const pcl_terrain::TerrainMap::Position centre = map.position(*it);
    const int label = world(centre.x(), centre.y());
    const float rest = (1.0f - confidence) / static_cast<float>(classes - 1);
    for (int k = 0; k < classes; ++k)
      map.classProbabilities()(k, cell) = label < 0 ? 1.0f / classes : (k == label ? confidence : rest);
    map.heights()[cell] = label < 0 ? 1.0f : 0.0f;
    map.heightVariances()[cell] = 0.01f;
    map.observations()[cell] = 1;
  }
  return map;
}

/** \brief The cell centres an FX6-like grid labels: 7 × 7 cells 40 cm apart, 0.6–3.0 m ahead
 * and ±1.2 m to the sides (49 cells, about the 28 classified and 18 obstacle cells of a campus
 * frame together). */
inline Eigen::Matrix2Xf
viewCells()
{
  Eigen::Matrix2Xf cells(2, 49);
  int j = 0;
  for (int ix = 0; ix < 7; ++ix)
    for (int iy = 0; iy < 7; ++iy)
      cells.col(j++) = Eigen::Vector2f(0.6f + 0.4f * ix, -1.2f + 0.4f * iy);
  return cells;
}

/** \brief What the robot at `pose` sees of `world`: each view cell's class, wrong (another class
 * at random) with probability `label_noise`; obstacle cells as occupied. */
inline pcl_terrain::LocalizationObservation
observe(const ClassAt& world, const pcl_terrain::Pose2d& pose, std::mt19937& rng, double label_noise = 0.1)
{
  const Eigen::Matrix2Xf cells = viewCells();
  const int classes = static_cast<int>(worldClasses().size());
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::uniform_int_distribution<int> other(1, classes - 1);
  std::vector<float> terrain, occupied;
  pcl_terrain::LocalizationObservation observation;
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  for (Eigen::Index j = 0; j < cells.cols(); ++j) {
    const double x = pose.x() + c * cells(0, j) - s * cells(1, j);
    const double y = pose.y() + s * cells(0, j) + c * cells(1, j);
    const int label = world(x, y);
    if (label < 0) {
      occupied.insert(occupied.end(), {cells(0, j), cells(1, j)});
      continue;
    }
    terrain.insert(terrain.end(), {cells(0, j), cells(1, j)});
    observation.terrain_labels.push_back(uniform(rng) < label_noise ? (label + other(rng)) % classes : label);
  }
  observation.terrain_cells = Eigen::Map<Eigen::Matrix2Xf>(terrain.data(), 2, static_cast<Eigen::Index>(terrain.size() / 2));
  observation.occupied_cells =
      Eigen::Map<Eigen::Matrix2Xf>(occupied.data(), 2, static_cast<Eigen::Index>(occupied.size() / 2));
  return observation;
}

/** \brief A world of 3 m × 3 m patches of random classes (seeded), with a 1 m wall segment in
 * every seventh patch: a layout that no other place repeats. */
inline ClassAt
patchworkWorld(std::uint32_t seed = 7, int patches = 12)
{
  std::mt19937 rng{seed};
  std::uniform_int_distribution<int> pick(0, static_cast<int>(worldClasses().size()) - 1);
  auto table = std::make_shared<std::vector<int>>(static_cast<std::size_t>(patches * patches));
  for (int& label : *table)
    label = pick(rng);
  return [table, patches](double x, double y) {
    const int px = std::clamp(static_cast<int>(std::floor(x / 3.0)), 0, patches - 1);
    const int py = std::clamp(static_cast<int>(std::floor(y / 3.0)), 0, patches - 1);
    const int patch = py * patches + px;
    const double fx = x - 3.0 * px, fy = y - 3.0 * py;
    if (patch % 7 == 3 && fx > 1.0 && fx < 2.0 && fy > 1.4 && fy < 1.6)
      return -1;
    return (*table)[static_cast<std::size_t>(patch)];
  };
}

} // namespace pcl_terrain_test
