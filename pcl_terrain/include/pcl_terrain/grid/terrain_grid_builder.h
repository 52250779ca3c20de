// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>

#include <pcl/pcl_base.h>

namespace pcl_terrain {

/** \brief Builds the terrain grid of a frame (§4.3, "Terrain grid").
 * \details Each finite input point is taken into the ground frame with the sensor→ground
 * transform (GroundPlaneEstimate::ground_T_sensor) and assigned to the cell its x–y projection
 * falls in; points outside the grid extent are counted but not stored. A cell's height is the
 * maximum height of its points; a cell higher than the obstacle height (0.15 m) holds an obstacle;
 * a non-obstacle cell with at least `min_points` points (10, §4.6) is classifiable.
 *
 * \code
 * pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
 * builder.setInputCloud(filtered);
 * builder.setGroundTransform(ground.ground_T_sensor);
 * pcl_terrain::TerrainGrid grid;
 * builder.compute(grid);
 * \endcode
 * \ingroup grid
 */
template <typename PointT>
class TerrainGridBuilder : public pcl::PCLBase<PointT> {
public:
  using Ptr = pcl::shared_ptr<TerrainGridBuilder<PointT>>;
  using ConstPtr = pcl::shared_ptr<const TerrainGridBuilder<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief Sets extent and cell size (default x ∈ [0, 8), y ∈ [−4, 4), 20 cm cells).
   * \throws InvalidParameter for an invalid geometry */
  void
  setGeometry(const GridGeometry& geometry);
  /** \brief See setGeometry(). */
  const GridGeometry&
  getGeometry() const
  {
    return geometry_;
  }

  /** \brief Sets the height above ground from which a cell holds an obstacle, metres
   * (default 0.15). \throws InvalidParameter unless > 0 */
  void
  setObstacleHeight(float height_m);
  /** \brief See setObstacleHeight(). */
  float
  getObstacleHeight() const
  {
    return obstacle_height_;
  }

  /** \brief Sets the minimum number of points of a classifiable cell (default 10, §4.6).
   * \throws InvalidParameter unless >= 1 */
  void
  setMinPoints(int min_points);
  /** \brief See setMinPoints(). */
  int
  getMinPoints() const
  {
    return min_points_;
  }

  /** \brief Sets the sensor→ground transform (default identity: the cloud is already in the
   * ground frame). */
  void
  setGroundTransform(const Eigen::Isometry3f& ground_T_sensor)
  {
    ground_T_sensor_ = ground_T_sensor;
  }
  /** \brief See setGroundTransform(). */
  const Eigen::Isometry3f&
  getGroundTransform() const
  {
    return ground_T_sensor_;
  }

  /** \brief Builds the grid of the input cloud (restricted to setIndices() if given).
   * \param[out] grid fully overwritten; an empty cloud gives a grid of empty cells
   * \throws InvalidParameter if no input cloud is set
   */
  void
  compute(TerrainGrid& grid);

private:
  GridGeometry geometry_;
  float obstacle_height_{0.15f};
  int min_points_{10};
  Eigen::Isometry3f ground_T_sensor_{Eigen::Isometry3f::Identity()};
  // Scratch per input point, kept to avoid reallocation per frame.
  std::vector<int> point_cells_;
  std::vector<float> point_heights_;
  std::vector<std::uint32_t> cursor_;
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/grid/impl/terrain_grid_builder.hpp>
#endif
