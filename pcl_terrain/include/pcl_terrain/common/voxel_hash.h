// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <array>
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

private:
  using Key = std::array<std::int32_t, 3>;

  inline Key
  keyOf(const Eigen::Vector3f& position) const;
  inline std::uint32_t
  bucketOf(const Key& key) const;

  float inverse_cell_size_;
  float search_radius_; // radius with a margin, so that rounding never skips a cube
  float radius_squared_;
  std::uint32_t bucket_mask_{0};
  std::vector<std::uint32_t> offsets_;     // bucket b owns [offsets_[b], offsets_[b + 1])
  std::vector<Eigen::Vector3f> positions_; // grouped by bucket
  std::vector<int> ids_;                   // aligned with positions_
};

} // namespace pcl_terrain
