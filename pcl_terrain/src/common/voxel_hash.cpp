// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/voxel_hash.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace {

// floor() for the cube index, inlined (std::floor is a library call on baseline x86-64); exact
// for the magnitudes the constructor documents. Beyond them (a stray return at 10⁹ m) the value
// is clamped, so that the conversion stays defined: such points share the outermost cubes, where
// the distance test still decides.
inline std::int32_t
floorToInt(float value)
{
  const auto truncated = static_cast<std::int32_t>(std::clamp(value, -2.0e9f, 2.0e9f));
  return truncated - (value < static_cast<float>(truncated) ? 1 : 0);
}

} // namespace

VoxelHash::Key
VoxelHash::keyOf(const Eigen::Vector3f& position) const
{
  return {floorToInt(position.x() * inverse_cell_size_), floorToInt(position.y() * inverse_cell_size_),
          floorToInt(position.z() * inverse_cell_size_)};
}

std::uint32_t
VoxelHash::bucketOf(const Key& key) const
{
  // Multiplicative mixing of the three coordinates (odd 64-bit constants), folded to 32 bits.
  const std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[0])) * 0x9E3779B97F4A7C15ull ^
                          static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[1])) * 0xC2B2AE3D27D4EB4Full ^
                          static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[2])) * 0x165667B19E3779F9ull;
  return static_cast<std::uint32_t>(h ^ (h >> 29) ^ (h >> 47)) & bucket_mask_;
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
  // Per axis the cubes [lo, hi] meeting the search ball: one or two of them (three when
  // rounding puts both ends just across cube faces).
  const Key lo = keyOf(query - Eigen::Vector3f::Constant(search_radius_));
  const Key hi = keyOf(query + Eigen::Vector3f::Constant(search_radius_));
  std::uint32_t visited[27];
  int visited_count = 0;
  int count = 0;
  for (std::int32_t x = lo[0]; x <= hi[0]; ++x)
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
        const std::uint32_t bucket = bucketOf({x, y, z});
        // Two of the cubes may share a bucket: scan it once, or its points count twice.
        if (std::find(visited, visited + visited_count, bucket) != visited + visited_count)
          continue;
        visited[visited_count++] = bucket;
        for (std::uint32_t i = offsets_[bucket]; i < offsets_[bucket + 1]; ++i) {
          if (ids_[i] == self || (positions_[i] - query).squaredNorm() > max_squared_distance)
            continue;
          if (++count >= limit)
            return count;
        }
      }
  return count;
}

} // namespace pcl_terrain
