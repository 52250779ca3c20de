// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <cmath>
#include <sstream>

namespace pcl_terrain {

void
GridGeometry::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::GridGeometry";
  check::greater(where, prefix + "cell_size", cell_size, 0.0f);
  check::greater(where, prefix + "x_max", x_max, x_min);
  check::greater(where, prefix + "y_max", y_max, y_min);
  // A grid of a million cells is a configuration mistake, not a terrain grid.
  const double cells = std::ceil((x_max - x_min) / cell_size) * std::ceil((y_max - y_min) / cell_size);
  check::inRange(where, prefix + "number of cells", cells, 1.0, 1e6);
  // rows() and cols() round an extent within 1e-4 cells down, so a cell far larger than the
  // extent leaves none (and the images sized from them would divide by zero).
  if (rows() < 1 || cols() < 1) {
    std::ostringstream message;
    message << "[" << where << "] " << prefix << "cell_size = " << cell_size << " leaves " << rows() << " rows x "
            << cols() << " columns over x in [" << x_min << ", " << x_max << "], y in [" << y_min << ", " << y_max
            << "]; expected a cell size up to the extent";
    throw InvalidParameter(message.str(), prefix + "cell_size", __FILE__, where, __LINE__);
  }
}

int
GridGeometry::rows() const
{
  return static_cast<int>(std::ceil((x_max - x_min) / cell_size - 1e-4f));
}

int
GridGeometry::cols() const
{
  return static_cast<int>(std::ceil((y_max - y_min) / cell_size - 1e-4f));
}

int
TerrainGrid::cellAt(float x, float y) const
{
  const float row = std::floor((x - geometry_.x_min) / geometry_.cell_size);
  const float col = std::floor((y - geometry_.y_min) / geometry_.cell_size);
  if (!(row >= 0.0f && row < static_cast<float>(rows_) && col >= 0.0f &&
        col < static_cast<float>(cols_)))
    return -1;
  return static_cast<int>(row) * cols_ + static_cast<int>(col);
}

Eigen::Vector3f
TerrainGrid::cellCentre(int cell) const
{
  const int row = cell / cols_;
  const int col = cell % cols_;
  return {geometry_.x_min + (static_cast<float>(row) + 0.5f) * geometry_.cell_size,
          geometry_.y_min + (static_cast<float>(col) + 0.5f) * geometry_.cell_size,
          0.0f};
}

std::array<Eigen::Vector3f, 4>
TerrainGrid::cellPolygon(int cell) const
{
  const Eigen::Vector3f centre = cellCentre(cell);
  const float h = 0.5f * geometry_.cell_size;
  // near right, far right, far left, near left: counter-clockwise seen from above (z up).
  return {centre + Eigen::Vector3f(-h, -h, 0.0f), centre + Eigen::Vector3f(h, -h, 0.0f),
          centre + Eigen::Vector3f(h, h, 0.0f), centre + Eigen::Vector3f(-h, h, 0.0f)};
}

std::array<Eigen::Vector3f, 4>
TerrainGrid::cellPolygonInSensor(int cell) const
{
  const Eigen::Isometry3f sensor_T_ground = ground_T_sensor_.inverse();
  std::array<Eigen::Vector3f, 4> corners = cellPolygon(cell);
  for (auto& corner : corners)
    corner = sensor_T_ground * corner;
  return corners;
}

TerrainGrid::Range<pcl::index_t>
TerrainGrid::pointIndices(int cell) const
{
  return {point_indices_.data() + offsets_[cell], point_indices_.data() + offsets_[cell + 1]};
}

TerrainGrid::Range<float>
TerrainGrid::pointHeights(int cell) const
{
  return {point_heights_.data() + offsets_[cell], point_heights_.data() + offsets_[cell + 1]};
}

} // namespace pcl_terrain
