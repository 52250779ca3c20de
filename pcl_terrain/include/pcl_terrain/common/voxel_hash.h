// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl_terrain {

/** \brief Exact fixed-radius neighbour queries in a uniform voxel hash.
 * \details Points are bucketed into cubes of side a little over 2 · `radius`, so the ball of
 * `radius` around a query meets at most 2 × 2 × 2 cubes (fewer when it lies inside its cube along
 * an axis), which are the only ones searched. Cubes are hashed into a table of at least twice as many
 * buckets as points, and the points are stored grouped by bucket (a counting sort: linear time,
 * no comparison sort, no node allocation), which keeps both the build and the queries
 * cache-friendly. A bucket may hold points of several cubes; that costs a distance test, never a
 * wrong count. Built once per cloud; queries are const and thread-safe.
 * \ingroup common
 */
class VoxelHash {
public:
  /** \brief Builds the hash.
   * \param[in] positions point coordinates (finite, and below 10 km from the origin, so that
   * cube indices fit in 32 bits and the 2 % search margin exceeds the rounding)
   * \param[in] ids an identifier per position (e.g. its index in the source cloud)
   * \param[in] radius the query radius the hash serves, in the units of positions, > 0
   * \throws InvalidParameter unless radius > 0 and there is one id per position
   */
  VoxelHash(const std::vector<Eigen::Vector3f>& positions,
            const std::vector<int>& ids,
            float radius);

  /** \brief Counts the points with distance <= radius of query, not counting id `self`.
   * \param[in] query the query position
   * \param[in] self an id to skip (the query point itself), or -1
   * \param[in] limit counting stops once this many are found
   * \return min(limit, number of such points)
   */
  int
  countWithin(const Eigen::Vector3f& query, int self, int limit) const
  {
    return countWithinSquared(query, self, limit, radius_squared_);
  }

  /** \brief Counts the points with squared distance <= max_squared_distance of query, not
   * counting id `self`; lets a caller reproduce another library's rounding at the radius.
   * \param[in] max_squared_distance at most radius² (points farther than the radius may be missed)
   * \return min(limit, number of such points)
   */
  int
  countWithinSquared(const Eigen::Vector3f& query, int self, int limit, float max_squared_distance) const;

  /** \brief Calls `visit(id, position)` for every point of the cubes that meet the ball of the
   * radius around query, each point once, until visit returns false.
   * \details A superset of the points within the radius (the caller tests the distance), so that
   * a caller can skip a candidate by its id before paying for the distance, as the Euclidean
   * clustering does for points already in the query's cluster.
   * \return false if visit stopped the search, true otherwise
   */
  template <typename Visit>
  bool
  forEachCandidate(const Eigen::Vector3f& query, Visit visit) const;

private:
  using Key = std::array<std::int32_t, 3>;

  Key
  keyOf(const Eigen::Vector3f& position) const;
  std::uint32_t
  bucketOf(const Key& key) const;

  float inverse_cell_size_;
  float search_radius_; // radius with a margin, so that rounding never skips a cube
  float radius_squared_;
  std::uint32_t bucket_mask_{0};
  std::vector<std::uint32_t> offsets_;     // bucket b owns [offsets_[b], offsets_[b + 1])
  std::vector<Eigen::Vector3f> positions_; // grouped by bucket
  std::vector<int> ids_;                   // aligned with positions_
};

/** \brief The largest squared distance that PCL's k-d tree (FLANN) counts as within `radius`,
 * so that `d² <= limit` reproduces its decision exactly, also for neighbours at the radius itself.
 * \details pcl::RadiusOutlierRemoval on a dense cloud takes the k-d tree's float d² of the
 * (m+1)-th nearest point and keeps the point if d² <= r² in double (`dense` = true); every radius
 * search of FLANN (a non-dense cloud there, pcl::EuclideanClusterExtraction always) counts
 * d² < float(r²).
 * \ingroup common
 */
inline float
pclSquaredRadiusLimit(double radius, bool dense)
{
  const double squared = radius * radius;
  const float rounded = static_cast<float>(squared);
  if (dense)
    return static_cast<double>(rounded) > squared ? std::nextafter(rounded, 0.0f) : rounded;
  return std::nextafter(rounded, 0.0f);
}

namespace detail {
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
} // namespace detail

inline VoxelHash::Key
VoxelHash::keyOf(const Eigen::Vector3f& position) const
{
  return {detail::floorToInt(position.x() * inverse_cell_size_),
          detail::floorToInt(position.y() * inverse_cell_size_),
          detail::floorToInt(position.z() * inverse_cell_size_)};
}

inline std::uint32_t
VoxelHash::bucketOf(const Key& key) const
{
  // Multiplicative mixing of the three coordinates (odd 64-bit constants), folded to 32 bits.
  const std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[0])) * 0x9E3779B97F4A7C15ull ^
                          static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[1])) * 0xC2B2AE3D27D4EB4Full ^
                          static_cast<std::uint64_t>(static_cast<std::uint32_t>(key[2])) * 0x165667B19E3779F9ull;
  return static_cast<std::uint32_t>(h ^ (h >> 29) ^ (h >> 47)) & bucket_mask_;
}

template <typename Visit>
bool
VoxelHash::forEachCandidate(const Eigen::Vector3f& query, Visit visit) const
{
  // Per axis the cubes [lo, hi] meeting the search ball: one or two of them (three when
  // rounding puts both ends just across cube faces).
  const Key lo = keyOf(query - Eigen::Vector3f::Constant(search_radius_));
  const Key hi = keyOf(query + Eigen::Vector3f::Constant(search_radius_));
  std::uint32_t visited[27];
  int visited_count = 0;
  for (std::int32_t x = lo[0]; x <= hi[0]; ++x)
    for (std::int32_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int32_t z = lo[2]; z <= hi[2]; ++z) {
        const std::uint32_t bucket = bucketOf({x, y, z});
        // Two of the cubes may share a bucket: scan it once, or its points are visited twice.
        if (std::find(visited, visited + visited_count, bucket) != visited + visited_count)
          continue;
        visited[visited_count++] = bucket;
        for (std::uint32_t i = offsets_[bucket]; i < offsets_[bucket + 1]; ++i)
          if (!visit(ids_[i], positions_[i]))
            return false;
      }
  return true;
}

} // namespace pcl_terrain
