// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>

#include <limits>
#include <vector>

namespace pcl_terrain {

/** \brief Euclidean cluster extraction (§6.6, Rusu 2009) that gives exactly the clusters of
 * pcl::EuclideanClusterExtraction with a k-d tree, several times faster.
 * \details A cluster is a maximal set of points connected by chains of neighbours closer than the
 * cluster tolerance r (default 0.2 m, §6.7); clusters with fewer than the minimum or more than
 * the maximum number of points are dropped. Only the finite points of setIndices() take part
 * (above-ground points, see AboveGroundFilter).
 *
 * The clusters are the connected components of that neighbour graph, joined in a union–find
 * forest. Organized clouds (the FX6's 29 × 59 frames) first join each point with its neighbours
 * in a small image window, which finds almost every connection; an exhaustive pass over a
 * uniform voxel hash of cell size r then completes the graph exactly, testing the distance only
 * to candidates not yet in the query's cluster (after the window, nearly all are). Unorganized
 * clouds (KITTI) go through the voxel hash alone. "Closer than r" is decided as PCL's FLANN
 * radius search decides it (d² < float(r²), common/voxel_hash.h), so points at exactly r apart
 * are split exactly as stock PCL splits them.
 *
 * Output, deterministic (PCL's own order among equally large clusters is unspecified): clusters
 * by size, largest first, equal sizes by their smallest point index; indices ascending in each.
 * \code
 * pcl_terrain::EuclideanClusterer<pcl::PointXYZI> clusterer;
 * clusterer.setInputCloud(valid);
 * clusterer.setIndices(above_ground);  // AboveGroundFilter's output
 * clusterer.setClusterTolerance(0.2);
 * std::vector<pcl::PointIndices> clusters;
 * clusterer.extract(clusters);
 * \endcode
 * \note Unlike pcl::EuclideanClusterExtraction on an organized cloud (which then defaults to
 * pcl::search::OrganizedNeighbor, an approximation for projective cameras that the FX6's
 * Lissajous scan is not), the result never depends on the organization; and a non-finite point
 * of the indices is left out, where PCL would make it a cluster of its own.
 * \ingroup objects
 */
template <typename PointT>
class EuclideanClusterer : public pcl::PCLBase<PointT> {
public:
  using Ptr = pcl::shared_ptr<EuclideanClusterer<PointT>>;
  using ConstPtr = pcl::shared_ptr<const EuclideanClusterer<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** \brief Sets the cluster tolerance r in metres (default 0.2 m, §6.7).
   * \throws InvalidParameter unless r > 0 */
  void
  setClusterTolerance(double tolerance);
  /** \brief See setClusterTolerance(). */
  double
  getClusterTolerance() const
  {
    return tolerance_;
  }

  /** \brief Sets the fewest points of a kept cluster (default 5; §6.6 drops clusters "where the
   * number of points is too low" without a number, 5 points sample a small stone at 5 m on the
   * FX6). \throws InvalidParameter unless >= 1 */
  void
  setMinClusterSize(int min_size);
  /** \brief See setMinClusterSize(). */
  int
  getMinClusterSize() const
  {
    return min_size_;
  }

  /** \brief Sets the most points of a kept cluster (default: no limit).
   * \throws InvalidParameter unless >= 1 */
  void
  setMaxClusterSize(int max_size);
  /** \brief See setMaxClusterSize(). */
  int
  getMaxClusterSize() const
  {
    return max_size_;
  }

  /** \brief Sets the half size w of the image window joined first in organized clouds: (2w + 1)²
   * pixels (default 2). It only trades the window's cost against distance tests of the exact
   * pass; the clusters do not depend on it. 0 switches the window off.
   * \throws InvalidParameter unless w >= 0 */
  void
  setWindowHalfSize(int half_size);
  /** \brief See setWindowHalfSize(). */
  int
  getWindowHalfSize() const
  {
    return window_half_size_;
  }

  /** \brief Extracts the clusters.
   * \param[out] clusters fully overwritten; each with the input's header; empty for an empty
   * input or no finite point
   * \throws InvalidParameter without input cloud, or if the minimum size exceeds the maximum
   */
  void
  extract(std::vector<pcl::PointIndices>& clusters);

private:
  double tolerance_{0.2};
  int min_size_{5};
  int max_size_{std::numeric_limits<int>::max()};
  int window_half_size_{2};
};

} // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/objects/impl/euclidean_clusterer.hpp>
#endif
