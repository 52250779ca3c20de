// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/voxel_hash.h>
#include <pcl_terrain/objects/euclidean_clusterer.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace pcl_terrain {

namespace detail {
/** Union–find over 0…n−1 with path halving; the root of a set is its smallest element, so that
 * the result is the same whatever order the unions come in. */
class DisjointSets {
public:
  explicit DisjointSets(int n) : parent_(static_cast<std::size_t>(n))
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int
  find(int a)
  {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  void
  unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<int> parent_;
};
} // namespace detail

template <typename PointT>
void
EuclideanClusterer<PointT>::setClusterTolerance(double tolerance)
{
  check::greater("pcl_terrain::EuclideanClusterer::setClusterTolerance", "cluster_tolerance", tolerance, 0.0);
  tolerance_ = tolerance;
}

template <typename PointT>
void
EuclideanClusterer<PointT>::setMinClusterSize(int min_size)
{
  check::atLeast("pcl_terrain::EuclideanClusterer::setMinClusterSize", "min_cluster_size", min_size, 1);
  min_size_ = min_size;
}

template <typename PointT>
void
EuclideanClusterer<PointT>::setMaxClusterSize(int max_size)
{
  check::atLeast("pcl_terrain::EuclideanClusterer::setMaxClusterSize", "max_cluster_size", max_size, 1);
  max_size_ = max_size;
}

template <typename PointT>
void
EuclideanClusterer<PointT>::setWindowHalfSize(int half_size)
{
  check::atLeast("pcl_terrain::EuclideanClusterer::setWindowHalfSize", "window_half_size", half_size, 0);
  window_half_size_ = half_size;
}

template <typename PointT>
void
EuclideanClusterer<PointT>::extract(std::vector<pcl::PointIndices>& clusters)
{
  clusters.clear();
  if (!this->initCompute())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::EuclideanClusterer::extract] no input cloud set");
  if (min_size_ > max_size_)
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::EuclideanClusterer::extract] min_cluster_size = "
                                            << min_size_ << " > max_cluster_size = " << max_size_
                                            << "; expected min_cluster_size <= max_cluster_size");
  const auto& cloud = *this->input_;
  // PCL passes the tolerance on as a float, and FLANN compares d² < float(r²).
  const float limit = pclSquaredRadiusLimit(static_cast<float>(tolerance_), false);

  // The finite points of the indices, each once, as slots 0…n−1.
  std::vector<int> slot_of(cloud.size(), -1);
  std::vector<int> members;
  std::vector<Eigen::Vector3f> positions;
  members.reserve(this->indices_->size());
  positions.reserve(this->indices_->size());
  for (const auto index : *this->indices_)
    if (slot_of[index] < 0 && pcl::isXYZFinite(cloud[index])) {
      slot_of[index] = static_cast<int>(members.size());
      members.push_back(index);
      positions.push_back(cloud[index].getVector3fMap());
    }
  const int n = static_cast<int>(members.size());
  if (n == 0) {
    this->deinitCompute();
    return;
  }
  detail::DisjointSets sets(n);
  const auto within = [&](int a, int b) { return (positions[a] - positions[b]).squaredNorm() <= limit; };

  // Window pass: each pixel pair once, from the earlier pixel to the later ones.
  if (cloud.isOrganized() && window_half_size_ > 0) {
    const int width = static_cast<int>(cloud.width);
    const int height = static_cast<int>(cloud.height);
    const int w = window_half_size_;
    for (int s = 0; s < n; ++s) {
      const int row = members[s] / width;
      const int col = members[s] % width;
      for (int dr = 0; dr <= w && row + dr < height; ++dr)
        for (int dc = dr == 0 ? 1 : -w; dc <= w; ++dc) {
          const int c = col + dc;
          if (c < 0 || c >= width)
            continue;
          const int t = slot_of[(row + dr) * width + c];
          if (t >= 0 && within(s, t))
            sets.unite(s, t);
        }
    }
  }

  // Exact pass: every pair within the radius. Pairs the window already joined are skipped by
  // their window components (one comparison, no distance and no union–find walk).
  std::vector<int> window_component(static_cast<std::size_t>(n));
  for (int s = 0; s < n; ++s)
    window_component[s] = sets.find(s);
  std::vector<int> ids(static_cast<std::size_t>(n));
  std::iota(ids.begin(), ids.end(), 0);
  const VoxelHash hash(positions, ids, static_cast<float>(tolerance_));
  for (int s = 0; s < n; ++s) {
    const Eigen::Vector3f query = positions[s];
    const int component = window_component[s];
    hash.forEachCandidate(query, [&](int t, const Eigen::Vector3f& position) {
      if (t > s && window_component[t] != component && (position - query).squaredNorm() <= limit)
        sets.unite(s, t);
      return true;
    });
  }

  std::vector<int> cluster_of_root(static_cast<std::size_t>(n), -1);
  std::vector<pcl::Indices> members_of;
  for (int s = 0; s < n; ++s) {
    const int root = sets.find(s);
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = static_cast<int>(members_of.size());
      members_of.emplace_back();
    }
    members_of[cluster_of_root[root]].push_back(members[s]);
  }
  for (auto& indices : members_of) {
    const auto size = static_cast<int>(indices.size());
    if (size < min_size_ || size > max_size_)
      continue;
    std::sort(indices.begin(), indices.end());
    pcl::PointIndices cluster;
    cluster.header = cloud.header;
    cluster.indices = std::move(indices);
    clusters.push_back(std::move(cluster));
  }
  std::sort(clusters.begin(), clusters.end(), [](const pcl::PointIndices& a, const pcl::PointIndices& b) {
    return a.indices.size() != b.indices.size() ? a.indices.size() > b.indices.size()
                                                : a.indices.front() < b.indices.front();
  });
  this->deinitCompute();
}

} // namespace pcl_terrain
