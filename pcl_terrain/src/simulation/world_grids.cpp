// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/simulation/world.h>

#include <algorithm>
#include <cmath>
#include <limits>

// The acceleration grids of World: regions by 1 m cells for regionAt(), obstacles by 2 m cells
// for the rays.

namespace pcl_terrain::simulation {

namespace {
constexpr float infinity = std::numeric_limits<float>::infinity();
constexpr float obstacle_cell_m = 2.0f;

/** Half the extent in x and y of the obstacle's footprint (a long wall covers few cells). */
Eigen::Vector2f
halfExtent(const Obstacle& obstacle, const Eigen::Vector2f& cos_sin)
{
  if (obstacle.shape == Shape::cylinder)
    return Eigen::Vector2f::Constant(obstacle.size.x());
  const float c = std::abs(cos_sin.x()), s = std::abs(cos_sin.y());
  const Eigen::Vector2f h = 0.5f * obstacle.size;
  return {c * h.x() + s * h.y(), s * h.x() + c * h.y()};
}

constexpr float region_cell_m = 1.0f;
} // namespace

void
World::buildRegionGrid()
{
  region_cells_.clear();
  region_cell_covered_.clear();
  region_grid_cols_ = region_grid_rows_ = 0;
  if (regions.empty())
    return;
  Eigen::AlignedBox2f all;
  for (const Eigen::AlignedBox2f& b : region_bounds_)
    all.extend(b);
  const Eigen::Vector2f lo = all.min(), hi = all.max();
  region_grid_origin_ = lo;
  region_grid_cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / region_cell_m)));
  region_grid_rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / region_cell_m)));
  const std::size_t cells = static_cast<std::size_t>(region_grid_cols_) * static_cast<std::size_t>(region_grid_rows_);
  region_cells_.assign(cells, {});
  region_cell_covered_.assign(cells, 0);
  for (int row = 0; row < region_grid_rows_; ++row)
    for (int col = 0; col < region_grid_cols_; ++col) {
      const Eigen::Vector2f cell_lo = lo + region_cell_m * Eigen::Vector2f(static_cast<float>(col), static_cast<float>(row));
      const Eigen::AlignedBox2f cell(cell_lo, cell_lo + Eigen::Vector2f::Constant(region_cell_m));
      const std::size_t index = static_cast<std::size_t>(row * region_grid_cols_ + col);
      std::vector<int>& candidates = region_cells_[index];
      // From the top (painted last) down: once a region covers the whole cell, those below never show.
      for (std::size_t r = regions.size(); r-- > 0;) {
        if (!region_bounds_[r].intersects(cell))
          continue;
        candidates.push_back(static_cast<int>(r));
        if (boxInPolygon(regions[r].polygon, cell)) {
          region_cell_covered_[index] = 1;
          break;
        }
      }
    }
}

void
World::buildObstacleGrid()
{
  grid_cells_.clear();
  grid_cols_ = grid_rows_ = 0;
  yaw_cos_sin_.clear();
  obstacle_top_ = -infinity;
  for (const Obstacle& ob : obstacles) {
    yaw_cos_sin_.emplace_back(std::cos(ob.yaw_rad), std::sin(ob.yaw_rad));
    obstacle_top_ = std::max(obstacle_top_, ob.z_max_m);
  }
  if (obstacles.empty())
    return;
  Eigen::Vector2f lo(infinity, infinity), hi(-infinity, -infinity);
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const Eigen::Vector2f h = halfExtent(obstacles[o], yaw_cos_sin_[o]);
    lo = lo.cwiseMin(obstacles[o].centre - h);
    hi = hi.cwiseMax(obstacles[o].centre + h);
  }
  grid_origin_ = lo;
  grid_cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / obstacle_cell_m)));
  grid_rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / obstacle_cell_m)));
  grid_cells_.assign(static_cast<std::size_t>(grid_cols_) * static_cast<std::size_t>(grid_rows_), {});
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const Obstacle& ob = obstacles[o];
    const Eigen::Vector2f h = halfExtent(ob, yaw_cos_sin_[o]);
    const int c0 = std::clamp(static_cast<int>(std::floor((ob.centre.x() - h.x() - lo.x()) / obstacle_cell_m)), 0, grid_cols_ - 1);
    const int c1 = std::clamp(static_cast<int>(std::floor((ob.centre.x() + h.x() - lo.x()) / obstacle_cell_m)), 0, grid_cols_ - 1);
    const int r0 = std::clamp(static_cast<int>(std::floor((ob.centre.y() - h.y() - lo.y()) / obstacle_cell_m)), 0, grid_rows_ - 1);
    const int r1 = std::clamp(static_cast<int>(std::floor((ob.centre.y() + h.y() - lo.y()) / obstacle_cell_m)), 0, grid_rows_ - 1);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col)
        grid_cells_[static_cast<std::size_t>(row * grid_cols_ + col)].push_back(static_cast<int>(o));
  }
}

int
World::regionAt(float x, float y) const
{
  const float gx = (x - region_grid_origin_.x()) / region_cell_m, gy = (y - region_grid_origin_.y()) / region_cell_m;
  // Outside the grid no region can contain the point (the grid spans every region's bounds).
  if (!(gx >= 0.0f && gy >= 0.0f && gx < static_cast<float>(region_grid_cols_) && gy < static_cast<float>(region_grid_rows_)))
    return -1;
  const std::size_t index = static_cast<std::size_t>(static_cast<int>(gy) * region_grid_cols_ + static_cast<int>(gx));
  const std::vector<int>& candidates = region_cells_[index];
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto r = static_cast<std::size_t>(candidates[k]);
    if (k + 1 == candidates.size() && region_cell_covered_[index])
      return candidates[k];
    if (region_bounds_[r].contains(Eigen::Vector2f(x, y)) && pointInPolygon(regions[r].polygon, x, y))
      return candidates[k];
  }
  return -1;
}

void
World::traverse(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m,
                const std::function<float(const std::vector<int>&)>& visit) const
{
  if (grid_cells_.empty())
    return;
  const float g = obstacle_cell_m;
  const Eigen::Vector2f lo = grid_origin_;
  const Eigen::Vector2f hi = lo + g * Eigen::Vector2f(static_cast<float>(grid_cols_), static_cast<float>(grid_rows_));
  // Clip the ground track to the grid box (slabs in x and y).
  float t_enter = 0.0f, t_exit = max_range_m;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(direction[axis]) < 1e-9f) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis])
        return;
      continue;
    }
    float t0 = (lo[axis] - origin[axis]) / direction[axis];
    float t1 = (hi[axis] - origin[axis]) / direction[axis];
    if (t0 > t1)
      std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_enter > t_exit)
    return;
  const Eigen::Vector2f start = origin.head<2>() + t_enter * direction.head<2>();
  int col = std::clamp(static_cast<int>(std::floor((start.x() - lo.x()) / g)), 0, grid_cols_ - 1);
  int row = std::clamp(static_cast<int>(std::floor((start.y() - lo.y()) / g)), 0, grid_rows_ - 1);
  const int step_col = direction.x() > 0.0f ? 1 : -1, step_row = direction.y() > 0.0f ? 1 : -1;
  auto boundary = [&](int axis, int index, int step) {
    if (std::abs(direction[axis]) < 1e-9f)
      return infinity;
    const float edge = lo[axis] + g * static_cast<float>(index + (step > 0 ? 1 : 0));
    return (edge - origin[axis]) / direction[axis];
  };
  float next_col = boundary(0, col, step_col), next_row = boundary(1, row, step_row);
  const float delta_col = std::abs(direction.x()) < 1e-9f ? infinity : g / std::abs(direction.x());
  const float delta_row = std::abs(direction.y()) < 1e-9f ? infinity : g / std::abs(direction.y());
  while (true) {
    const float cell_exit = std::min({next_col, next_row, t_exit});
    const float best = visit(grid_cells_[static_cast<std::size_t>(row * grid_cols_ + col)]);
    if (best <= cell_exit || cell_exit >= t_exit)
      return;
    if (next_col < next_row) {
      col += step_col;
      next_col += delta_col;
      if (col < 0 || col >= grid_cols_)
        return;
    }
    else {
      row += step_row;
      next_row += delta_row;
      if (row < 0 || row >= grid_rows_)
        return;
    }
  }
}

} // namespace pcl_terrain::simulation
