// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/voxel_hash.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

VoxelHash::VoxelHash(const std::vector<Eigen::Vector3f>& positions,
                     const std::vector<int>& ids,
                     float radius)
: radius_squared_(radius * radius)
{
  check::greater("pcl_terrain::VoxelHash", "radius", radius, 0.0f);
  if (positions.size() != ids.size())
    PCL_TERRAIN_THROW(InvalidParameter,
                      "[pcl_terrain::VoxelHash] " << positions.size() << " positions but "
                                                  << ids.size() << " ids; expected equal");
  // The cubes searched are those meeting the ball of search_radius_ (2 % over the radius, far more
  // than float rounding of any coordinate below 10 km); cubes of twice that side make them at
  // most two per axis.
  search_radius_ = radius * 1.02f;
  inverse_cell_size_ = 1.0f / (2.0f * search_radius_);

  std::uint32_t buckets = 16;
  while (buckets < 2 * positions.size())
    buckets *= 2;
  bucket_mask_ = buckets - 1;

  // Counting sort by bucket: count (shifted by one), prefix sums, scatter.
  std::vector<std::uint32_t> point_bucket(positions.size());
  offsets_.assign(buckets + 1, 0u);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    point_bucket[i] = bucketOf(keyOf(positions[i]));
    ++offsets_[point_bucket[i] + 1];
  }
  for (std::uint32_t b = 0; b < buckets; ++b)
    offsets_[b + 1] += offsets_[b];
  std::vector<std::uint32_t> cursor(offsets_.begin(), offsets_.end() - 1);
  positions_.resize(positions.size());
  ids_.resize(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const std::uint32_t slot = cursor[point_bucket[i]]++;
    positions_[slot] = positions[i];
    ids_[slot] = ids[i];
  }
}

int
VoxelHash::countWithinSquared(const Eigen::Vector3f& query,
                              int self,
                              int limit,
                              float max_squared_distance) const
{
  int count = 0;
  forEachCandidate(query, [&](int id, const Eigen::Vector3f& position) {
    if (id == self || (position - query).squaredNorm() > max_squared_distance)
      return true;
    return ++count < limit;
  });
  return count;
}

} // namespace pcl_terrain
