// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/types.h>

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Extent and resolution of a terrain grid in the ground frame (x forward, y left), metres.
 * \details Cell (row, col) covers x ∈ [x_min + row·s, x_min + (row+1)·s) and
 * y ∈ [y_min + col·s, y_min + (col+1)·s), s = cell_size; its linear index is row · cols + col.
 * Rows therefore run forward, columns to the left (docs/conventions.md has the picture).
 */
struct GridGeometry {
  float x_min{0.0f};     ///< near edge, metres ahead of the sensor footprint
  float x_max{8.0f};     ///< far edge
  float y_min{-4.0f};    ///< right edge
  float y_max{4.0f};     ///< left edge
  float cell_size{0.2f}; ///< side of a cell, metres (20 cm, §4.6)

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
  /** \brief Number of rows (along x). */
  int
  rows() const;
  /** \brief Number of columns (along y). */
  int
  cols() const;
};

/** \brief The terrain grid of one frame (§4.3): points assigned to 2-D cells on the ground plane.
 * \details Produced by TerrainGridBuilder. Every cell knows its points (indices into the cloud
 * the grid was built from, and their heights above ground), its height (maximum height of its
 * points, NaN when empty), whether it holds an obstacle (height above the obstacle threshold) and
 * whether it has enough points for LiDAR classification. Storage is compressed: the point indices
 * of all cells lie in one array ordered by cell.
 * \ingroup grid
 */
class TerrainGrid {
public:
  /** \brief A contiguous range of values belonging to one cell. */
  template <typename T>
  struct Range {
    const T* first;
    const T* last;
    const T*
    begin() const
    {
      return first;
    }
    const T*
    end() const
    {
      return last;
    }
    std::size_t
    size() const
    {
      return static_cast<std::size_t>(last - first);
    }
    bool
    empty() const
    {
      return first == last;
    }
  };

  TerrainGrid() = default;

  /** \brief The geometry. */
  const GridGeometry&
  geometry() const
  {
    return geometry_;
  }
  int
  rows() const
  {
    return rows_;
  }
  int
  cols() const
  {
    return cols_;
  }
  /** \brief Number of cells, rows() · cols(). */
  int
  size() const
  {
    return rows_ * cols_;
  }

  /** \brief Linear index of the cell containing ground-frame (x, y), or -1 outside the grid. */
  int
  cellAt(float x, float y) const;
  /** \brief Centre of a cell in the ground frame (z = 0), metres. */
  Eigen::Vector3f
  cellCentre(int cell) const;
  /** \brief Corners of a cell on the ground plane, counter-clockwise seen from above, starting at
   * the near right corner, in the ground frame. */
  std::array<Eigen::Vector3f, 4>
  cellPolygon(int cell) const;
  /** \brief The same corners in the sensor frame (for projection into the camera, §4.5). */
  std::array<Eigen::Vector3f, 4>
  cellPolygonInSensor(int cell) const;

  /** \brief Indices (into the source cloud) of a cell's points, in input order. */
  Range<pcl::index_t>
  pointIndices(int cell) const;
  /** \brief Heights above ground of a cell's points, aligned with pointIndices(), metres. */
  Range<float>
  pointHeights(int cell) const;
  /** \brief Number of points in a cell. */
  int
  pointCount(int cell) const
  {
    return static_cast<int>(offsets_[cell + 1] - offsets_[cell]);
  }
  /** \brief Maximum point height of a cell, metres; NaN for an empty cell. */
  float
  height(int cell) const
  {
    return heights_[cell];
  }
  /** \brief Whether the cell's height exceeds the obstacle threshold. */
  bool
  isObstacle(int cell) const
  {
    return (flags_[cell] & obstacle_flag) != 0;
  }
  /** \brief Whether the cell is free of obstacles and has the minimum number of points. */
  bool
  isClassifiable(int cell) const
  {
    return (flags_[cell] & classifiable_flag) != 0;
  }

  /** \brief The transform from the sensor frame (of the source cloud) into the ground frame. */
  const Eigen::Isometry3f&
  groundFromSensor() const
  {
    return ground_T_sensor_;
  }
  /** \brief The sensor origin in the ground frame; its z is the sensor's height above ground. */
  Eigen::Vector3f
  sensorOrigin() const
  {
    return ground_T_sensor_.translation();
  }
  /** \brief Number of points that fell outside the grid (or were not finite). */
  std::size_t
  pointsOutside() const
  {
    return points_outside_;
  }
  /** \brief Number of points of the cloud the grid was built from (all of them, not only the
   * indices used), so that a consumer can tell that it was handed another cloud. */
  std::size_t
  sourceCloudSize() const
  {
    return source_cloud_size_;
  }

private:
  template <typename PointT>
  friend class TerrainGridBuilder;

  static constexpr std::uint8_t obstacle_flag = 1;
  static constexpr std::uint8_t classifiable_flag = 2;

  GridGeometry geometry_;
  int rows_{0};
  int cols_{0};
  Eigen::Isometry3f ground_T_sensor_{Eigen::Isometry3f::Identity()};
  std::vector<std::uint32_t> offsets_{0}; // cell c owns [offsets_[c], offsets_[c + 1])
  std::vector<pcl::index_t> point_indices_;
  std::vector<float> point_heights_;
  std::vector<float> heights_;
  std::vector<std::uint8_t> flags_;
  std::size_t points_outside_{0};
  std::size_t source_cloud_size_{0};
};

} // namespace pcl_terrain
