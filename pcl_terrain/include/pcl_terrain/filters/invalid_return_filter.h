// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/filters/filter_indices.h>

namespace pcl_terrain {

/** \brief Removes invalid LiDAR returns: non-finite coordinates and, for point types with an
 * intensity field, an intensity that is not positive (§4.3.1).
 * \details The FX6 marks a missing return (nothing hit, too far, too shiny) with intensity 0.
 * Other sensors (KITTI's HDL-64E) report a legitimate remission of 0 on dark surfaces: switch the
 * intensity test off for them with setRemoveZeroIntensity(false).
 *
 * With setKeepOrganized(true) the removed points are set to NaN in place, so that point indices
 * (and per-point labels) stay aligned with the sensor frame; that is how the pipeline uses it.
 *
 * \code
 * pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> invalid;
 * invalid.setInputCloud(frame);
 * invalid.setKeepOrganized(true);
 * pcl::PointCloud<pcl::PointXYZI> valid;
 * invalid.filter(valid);
 * \endcode
 * \ingroup filters
 */
template <typename PointT>
class InvalidReturnFilter : public pcl::FilterIndices<PointT> {
public:
  using Ptr = pcl::shared_ptr<InvalidReturnFilter<PointT>>;
  using ConstPtr = pcl::shared_ptr<const InvalidReturnFilter<PointT>>;
  using PointCloud = typename pcl::FilterIndices<PointT>::PointCloud;

  /** \brief Constructs the filter.
   * \param[in] extract_removed_indices whether removed indices are kept (getRemovedIndices());
   * setKeepOrganized(true) needs them
   */
  explicit InvalidReturnFilter(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "InvalidReturnFilter";
  }

  /** \brief Whether a non-positive intensity marks a point invalid (default true, as on the FX6).
   * \note Has no effect for point types without an intensity field.
   */
  void
  setRemoveZeroIntensity(bool remove)
  {
    remove_zero_intensity_ = remove;
  }

  /** \brief See setRemoveZeroIntensity(). */
  bool
  getRemoveZeroIntensity() const
  {
    return remove_zero_intensity_;
  }

protected:
  void
  applyFilter(pcl::Indices& indices) override;

private:
  bool remove_zero_intensity_{true};
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/filters/impl/invalid_return_filter.hpp>
#endif
