// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_terrain {

/** \brief Exact fixed-radius neighbour queries in a uniform voxel hash.
 * \details Points are bucketed into cubes of side `radius`, so every point within `radius` of a
 * query lies in the 27 cubes around it. The points are stored grouped by cube, which keeps the
 * queries cache-friendly. Built once per cloud; queries are const and thread-safe.
 * \ingroup common
 */
class VoxelHash {
public:
  /** \brief Builds the hash.
   * \param[in] positions point coordinates
   * \param[in] ids an identifier per position (e.g. its index in the source cloud)
   * \param[in] radius the query radius the hash serves, in the units of positions, > 0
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
   * \param[in] max_squared_distance at most radius² (points beyond the 27 cubes are not seen)
   * \return min(limit, number of such points)
   */
  int
  countWithinSquared(const Eigen::Vector3f& query, int self, int limit, float max_squared_distance) const;

private:
  using Key = std::array<std::int32_t, 3>;
  struct KeyHash {
    std::size_t
    operator()(const Key& key) const noexcept;
  };
  struct Range {
    std::uint32_t begin;
    std::uint32_t end;
  };

  Key
  keyOf(const Eigen::Vector3f& position) const;

  float inverse_cell_size_;
  float radius_squared_;
  std::vector<Eigen::Vector3f> positions_; // grouped by voxel
  std::vector<int> ids_;                   // aligned with positions_
  std::unordered_map<Key, Range, KeyHash> voxels_;
};

} // namespace pcl_terrain
