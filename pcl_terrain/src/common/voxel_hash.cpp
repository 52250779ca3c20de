// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/voxel_hash.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pcl_terrain {

std::size_t
VoxelHash::KeyHash::operator()(const Key& key) const noexcept
{
  // Large primes (Teschner et al. 2003), good enough to spread neighbouring voxels.
  return (static_cast<std::size_t>(key[0]) * 73856093u) ^
         (static_cast<std::size_t>(key[1]) * 19349663u) ^
         (static_cast<std::size_t>(key[2]) * 83492791u);
}

VoxelHash::Key
VoxelHash::keyOf(const Eigen::Vector3f& position) const
{
  return {static_cast<std::int32_t>(std::floor(position.x() * inverse_cell_size_)),
          static_cast<std::int32_t>(std::floor(position.y() * inverse_cell_size_)),
          static_cast<std::int32_t>(std::floor(position.z() * inverse_cell_size_))};
}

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
  // Slightly larger cubes keep "within radius ⇒ adjacent cube" true despite rounding.
  inverse_cell_size_ = 1.0f / (radius * 1.0001f);

  std::vector<Key> keys(positions.size());
  std::transform(positions.begin(), positions.end(), keys.begin(),
                 [this](const Eigen::Vector3f& p) { return keyOf(p); });
  std::vector<std::uint32_t> order(positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&keys](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });

  positions_.resize(positions.size());
  ids_.resize(positions.size());
  voxels_.reserve(positions.size() / 2 + 1);
  for (std::uint32_t i = 0; i < order.size(); ++i) {
    positions_[i] = positions[order[i]];
    ids_[i] = ids[order[i]];
    const Key& key = keys[order[i]];
    if (i == 0 || key != keys[order[i - 1]])
      voxels_.emplace(key, Range{i, i + 1});
    else
      voxels_[key].end = i + 1;
  }
}

int
VoxelHash::countWithinSquared(const Eigen::Vector3f& query,
                              int self,
                              int limit,
                              float max_squared_distance) const
{
  const Key centre = keyOf(query);
  int count = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto voxel = voxels_.find({centre[0] + dx, centre[1] + dy, centre[2] + dz});
        if (voxel == voxels_.end())
          continue;
        for (std::uint32_t i = voxel->second.begin; i < voxel->second.end; ++i) {
          if (ids_[i] == self || (positions_[i] - query).squaredNorm() > max_squared_distance)
            continue;
          if (++count >= limit)
            return count;
        }
      }
  return count;
}

} // namespace pcl_terrain
