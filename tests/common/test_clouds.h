// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Seeded input clouds shared by the unit tests and the benchmarks.

#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstring>
#include <limits>
#include <random>
#include <utility>

namespace pcl_terrain_test {

/** \brief A PointXYZI from its fields. */
inline pcl::PointXYZI
makePoint(float x, float y, float z, float intensity = 0.5f)
{
  pcl::PointXYZI point;
  point.x = x;
  point.y = y;
  point.z = z;
  point.intensity = intensity;
  return point;
}

/** \brief Whether two clouds hold the same points bit for bit, field by field (x, y, z, intensity).
 *
 * Not one memcmp over the points: pcl::PointXYZI has padding that its constructors leave
 * uninitialized, so two equal clouds may differ there (AddressSanitizer's allocator shows it).
 * Bits, not values, so that NaN returns compare equal and -0 differs from +0.
 */
inline bool
samePointBits(const pcl::PointCloud<pcl::PointXYZI>& a, const pcl::PointCloud<pcl::PointXYZI>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const float fa[4]{a[i].x, a[i].y, a[i].z, a[i].intensity}, fb[4]{b[i].x, b[i].y, b[i].z, b[i].intensity};
    if (std::memcmp(fa, fb, sizeof(fa)) != 0)
      return false;
  }
  return true;
}

/** \brief A cluster of the given point indices. */
inline pcl::PointIndices
clusterOf(pcl::Indices indices)
{
  pcl::PointIndices cluster;
  cluster.indices = std::move(indices);
  return cluster;
}

/** \brief A cloud of `size` points in the cube [0, extent]³: half of them in a few Gaussian
 * clusters (dense, mostly kept by an outlier filter), half uniform (sparse, mostly removed), so
 * that a radius filter has both outcomes to get right. Intensities uniform in (0, 1].
 */
template <typename PointT = pcl::PointXYZI>
typename pcl::PointCloud<PointT>::Ptr
randomClusteredCloud(std::size_t size, float extent, std::mt19937& rng)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<PointT>>();
  std::uniform_real_distribution<float> uniform(0.0f, extent);
  std::uniform_real_distribution<float> unit(std::numeric_limits<float>::min(), 1.0f);
  std::normal_distribution<float> spread(0.0f, 0.04f * extent);
  constexpr int cluster_count = 5;
  Eigen::Vector3f centres[cluster_count];
  for (auto& centre : centres)
    centre = {uniform(rng), uniform(rng), uniform(rng)};
  cloud->reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    PointT point;
    if (i % 2 == 0) {
      const Eigen::Vector3f& centre = centres[(i / 2) % cluster_count];
      point.getVector3fMap() = centre + Eigen::Vector3f(spread(rng), spread(rng), spread(rng));
    }
    else {
      point.getVector3fMap() = Eigen::Vector3f(uniform(rng), uniform(rng), uniform(rng));
    }
    if constexpr (pcl::traits::has_intensity_v<PointT>)
      point.intensity = unit(rng);
    cloud->push_back(point);
  }
  cloud->is_dense = true;
  return cloud;
}

/** \brief Sets about `fraction` of the points' coordinates to NaN (and a few to ±Inf), marking
 * the cloud not dense. */
template <typename PointT>
void
corruptPoints(pcl::PointCloud<PointT>& cloud, float fraction, std::mt19937& rng)
{
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (auto& point : cloud) {
    const float draw = unit(rng);
    if (draw < 0.8f * fraction)
      point.x = point.y = point.z = std::numeric_limits<float>::quiet_NaN();
    else if (draw < 0.9f * fraction)
      point.y = std::numeric_limits<float>::infinity();
    else if (draw < fraction)
      point.z = -std::numeric_limits<float>::infinity();
  }
  cloud.is_dense = false;
}

/** \brief The same points in the same order as one row (width = size, height = 1). */
template <typename PointT>
typename pcl::PointCloud<PointT>::Ptr
unorganizedCopy(const pcl::PointCloud<PointT>& cloud)
{
  auto copy = pcl::make_shared<pcl::PointCloud<PointT>>(cloud);
  copy->width = static_cast<std::uint32_t>(copy->size());
  copy->height = 1;
  return copy;
}

} // namespace pcl_terrain_test
