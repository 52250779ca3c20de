// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/localization/terrain_segments.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

TerrainSegments::TerrainSegments(const TerrainMap& map)
: origin_(map.origin()), resolution_(map.resolution()), size_(map.size())
{
  const int cells = map.cellCount();
  std::vector<int> classes(static_cast<std::size_t>(cells));
  for (int cell = 0; cell < cells; ++cell)
    classes[static_cast<std::size_t>(cell)] = map.mostProbableClass(cell);
  segment_of_cell_.assign(static_cast<std::size_t>(cells), -1);

  // Flood fill with an explicit stack: a segment can hold millions of cells.
  std::vector<int> stack;
  for (int seed = 0; seed < cells; ++seed) {
    const int label = classes[static_cast<std::size_t>(seed)];
    if (label == no_class || segment_of_cell_[static_cast<std::size_t>(seed)] >= 0)
      continue;
    const int segment = segmentCount();
    segment_classes_.push_back(label);
    segment_of_cell_[static_cast<std::size_t>(seed)] = segment;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int cell = stack.back();
      stack.pop_back();
      const int x = cell % size_.x(), y = cell / size_.x();
      const int neighbours[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& n : neighbours) {
        if (n[0] < 0 || n[1] < 0 || n[0] >= size_.x() || n[1] >= size_.y())
          continue;
        const int next = n[1] * size_.x() + n[0];
        if (classes[static_cast<std::size_t>(next)] == label && segment_of_cell_[static_cast<std::size_t>(next)] < 0) {
          segment_of_cell_[static_cast<std::size_t>(next)] = segment;
          stack.push_back(next);
        }
      }
    }
  }
}

int
TerrainSegments::segmentAt(const TerrainMap::Position& position) const
{
  const double fx = std::floor((position.x() - origin_.x()) / resolution_);
  const double fy = std::floor((position.y() - origin_.y()) / resolution_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < size_.x() && fy < size_.y()))
    return -1;
  return segment_of_cell_[static_cast<std::size_t>(static_cast<int>(fy) * size_.x() + static_cast<int>(fx))];
}

bool
TerrainSegments::isNear(const TerrainMap::Position& position, int segment, double radius_m) const
{
  if (segment < 0 || !position.allFinite())
    return false;
  if (segmentAt(position) == segment)
    return true;
  const Eigen::Vector2d cell = (position - origin_) / resolution_; // continuous cell coordinates
  const double reach = radius_m / resolution_;
  const int x_min = std::max(0, static_cast<int>(std::floor(cell.x() - reach)));
  const int y_min = std::max(0, static_cast<int>(std::floor(cell.y() - reach)));
  const int x_max = std::min(size_.x() - 1, static_cast<int>(std::floor(cell.x() + reach)));
  const int y_max = std::min(size_.y() - 1, static_cast<int>(std::floor(cell.y() + reach)));
  for (int y = y_min; y <= y_max; ++y)
    for (int x = x_min; x <= x_max; ++x) {
      if (segment_of_cell_[static_cast<std::size_t>(y * size_.x() + x)] != segment)
        continue;
      const double dx = std::max({x - cell.x(), 0.0, cell.x() - (x + 1)});
      const double dy = std::max({y - cell.y(), 0.0, cell.y() - (y + 1)});
      if (dx * dx + dy * dy <= reach * reach)
        return true;
    }
  return false;
}

} // namespace pcl_terrain
