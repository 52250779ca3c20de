// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/filters/filter_indices.h>

#include <Eigen/Geometry>

namespace pcl_terrain {

/** \brief Keeps the points above the ground plane: those whose ground-frame height exceeds the
 * obstacle height, the input of object detection (§6.6).
 * \details A finite point p is kept when the z of `ground_T_sensor · p` is greater than the
 * minimum height (default 0.15 m, the terrain grid's obstacle height, §4.3), so that the points
 * clustered into objects are those that make the grid's obstacle cells. Non-finite points are
 * removed.
 * \code
 * pcl_terrain::AboveGroundFilter<pcl::PointXYZI> above;
 * above.setInputCloud(valid);
 * above.setIndices(kept);                                  // radius-outlier inliers
 * above.setGroundTransform(ground.ground_T_sensor);
 * pcl::Indices above_ground;
 * above.filter(above_ground);
 * \endcode
 * \ingroup objects
 */
template <typename PointT>
class AboveGroundFilter : public pcl::FilterIndices<PointT> {
public:
  using Ptr = pcl::shared_ptr<AboveGroundFilter<PointT>>;
  using ConstPtr = pcl::shared_ptr<const AboveGroundFilter<PointT>>;
  using PointCloud = typename pcl::FilterIndices<PointT>::PointCloud;

  /** \brief Constructs the filter.
   * \param[in] extract_removed_indices whether removed indices are kept (getRemovedIndices())
   */
  explicit AboveGroundFilter(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "AboveGroundFilter";
  }

  /** \brief Sets the sensor→ground transform (GroundPlaneEstimate::ground_T_sensor; default
   * identity: the cloud is already in the ground frame). */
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

  /** \brief Sets the height above ground a kept point must exceed, metres (default 0.15, §4.3).
   * \throws InvalidParameter unless finite */
  void
  setMinHeight(float height_m);
  /** \brief See setMinHeight(). */
  float
  getMinHeight() const
  {
    return min_height_;
  }

protected:
  void
  applyFilter(pcl::Indices& indices) override;

private:
  Eigen::Isometry3f ground_T_sensor_{Eigen::Isometry3f::Identity()};
  float min_height_{0.15f};
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/objects/impl/above_ground_filter.hpp>
#endif
