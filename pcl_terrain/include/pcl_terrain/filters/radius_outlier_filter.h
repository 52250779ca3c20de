// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/filters/filter_indices.h>

namespace pcl_terrain {

/** \brief Radius outlier removal (§4.3.1) that gives exactly the result of
 * pcl::RadiusOutlierRemoval, several times faster.
 * \details A point is kept when at least `m` other finite points of the input cloud lie within
 * radius `r` of it (defaults r = 0.15 m, m = 3, §4.6). As in pcl::RadiusOutlierRemoval, only the
 * points of setIndices() are tested, but all finite points of the input count as neighbours.
 *
 * Organized clouds (the FX6's 29 × 59 frames) are searched first in a small image window around
 * each point, stopping as soon as `m` neighbours are found; only a point that the window cannot
 * confirm is checked exhaustively, in a uniform voxel hash of cell size `r` built on first need.
 * Unorganized clouds use the voxel hash directly. Both searches are exact, so the output is
 * identical to stock PCL's (with a k-d tree) index for index.
 *
 * \code
 * pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> outliers;
 * outliers.setInputCloud(valid);
 * outliers.setRadiusSearch(0.15);
 * outliers.setMinNeighborsInRadius(3);
 * pcl::Indices kept;
 * outliers.filter(kept);
 * \endcode
 * \ingroup filters
 */
template <typename PointT>
class RadiusOutlierFilter : public pcl::FilterIndices<PointT> {
public:
  using Ptr = pcl::shared_ptr<RadiusOutlierFilter<PointT>>;
  using ConstPtr = pcl::shared_ptr<const RadiusOutlierFilter<PointT>>;
  using PointCloud = typename pcl::FilterIndices<PointT>::PointCloud;

  /** \brief Constructs the filter.
   * \param[in] extract_removed_indices whether removed indices are kept (getRemovedIndices())
   */
  explicit RadiusOutlierFilter(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "RadiusOutlierFilter";
  }

  /** \brief Sets the neighbourhood radius r in metres (default 0.15 m, §4.6).
   * \throws InvalidParameter unless radius > 0
   */
  void
  setRadiusSearch(double radius);

  /** \brief See setRadiusSearch(). */
  double
  getRadiusSearch() const
  {
    return radius_;
  }

  /** \brief Sets the number m of neighbours (the point itself not counted) a point needs to be
   * kept (default 3, §4.6). \throws InvalidParameter unless m >= 0
   */
  void
  setMinNeighborsInRadius(int min_neighbors);

  /** \brief See setMinNeighborsInRadius(). */
  int
  getMinNeighborsInRadius() const
  {
    return min_neighbors_;
  }

  /** \brief Sets the half size w of the image window searched first in organized clouds: the
   * window holds (2w + 1)² pixels (default 2). It trades window cost against fallbacks to the
   * exhaustive search; the result does not depend on it. \throws InvalidParameter unless w >= 1
   */
  void
  setWindowHalfSize(int half_size);

  /** \brief See setWindowHalfSize(). */
  int
  getWindowHalfSize() const
  {
    return window_half_size_;
  }

protected:
  void
  applyFilter(pcl::Indices& indices) override;

private:
  double radius_{0.15};
  int min_neighbors_{3};
  int window_half_size_{2};
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/filters/impl/radius_outlier_filter.hpp>
#endif
