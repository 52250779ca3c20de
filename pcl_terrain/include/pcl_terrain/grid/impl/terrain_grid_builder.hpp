// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <limits>

namespace pcl_terrain {

template <typename PointT>
void
TerrainGridBuilder<PointT>::setGeometry(const GridGeometry& geometry)
{
  geometry.validate();
  geometry_ = geometry;
}

template <typename PointT>
void
TerrainGridBuilder<PointT>::setObstacleHeight(float height_m)
{
  check::greater("pcl_terrain::TerrainGridBuilder::setObstacleHeight", "obstacle_height",
                 height_m, 0.0f);
  obstacle_height_ = height_m;
}

template <typename PointT>
void
TerrainGridBuilder<PointT>::setMinPoints(int min_points)
{
  check::atLeast("pcl_terrain::TerrainGridBuilder::setMinPoints", "min_points", min_points, 1);
  min_points_ = min_points;
}

template <typename PointT>
void
TerrainGridBuilder<PointT>::compute(TerrainGrid& grid)
{
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::TerrainGridBuilder::compute] no input cloud set");
  const auto& cloud = *this->input_;
  const auto& indices = *this->indices_;

  grid.geometry_ = geometry_;
  grid.rows_ = geometry_.rows();
  grid.cols_ = geometry_.cols();
  grid.ground_T_sensor_ = ground_T_sensor_;
  grid.source_cloud_size_ = cloud.size();
  const int cells = grid.size();

  // Pass 1: the cell of every point, and the number of points per cell (shifted by one).
  point_cells_.resize(indices.size());
  point_heights_.resize(indices.size());
  grid.offsets_.assign(cells + 1, 0u);
  const Eigen::Matrix3f rotation = ground_T_sensor_.linear();
  const Eigen::Vector3f translation = ground_T_sensor_.translation();
  std::size_t outside = 0;
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const PointT& point = cloud[indices[i]];
    int cell = -1;
    if (pcl::isXYZFinite(point)) {
      const Eigen::Vector3f ground = rotation * point.getVector3fMap() + translation;
      cell = grid.cellAt(ground.x(), ground.y());
      point_heights_[i] = ground.z();
    }
    point_cells_[i] = cell;
    if (cell >= 0)
      ++grid.offsets_[cell + 1];
    else
      ++outside;
  }
  grid.points_outside_ = outside;

  // Pass 2: counting sort of the points into their cells.
  for (int c = 0; c < cells; ++c)
    grid.offsets_[c + 1] += grid.offsets_[c];
  const std::size_t stored = grid.offsets_[cells];
  grid.point_indices_.resize(stored);
  grid.point_heights_.resize(stored);
  cursor_.assign(grid.offsets_.begin(), grid.offsets_.end() - 1);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const int cell = point_cells_[i];
    if (cell < 0)
      continue;
    const std::uint32_t slot = cursor_[cell]++;
    grid.point_indices_[slot] = indices[i];
    grid.point_heights_[slot] = point_heights_[i];
  }

  // Cell height (max z), obstacle and classifiable flags.
  grid.heights_.assign(cells, std::numeric_limits<float>::quiet_NaN());
  grid.flags_.assign(cells, 0u);
  for (int c = 0; c < cells; ++c) {
    const auto heights = grid.pointHeights(c);
    if (heights.empty())
      continue;
    const float height = *std::max_element(heights.begin(), heights.end());
    grid.heights_[c] = height;
    if (height > obstacle_height_)
      grid.flags_[c] = TerrainGrid::obstacle_flag;
    else if (static_cast<int>(heights.size()) >= min_points_)
      grid.flags_[c] = TerrainGrid::classifiable_flag;
  }
  this->deinitCompute();
}

} // namespace pcl_terrain
