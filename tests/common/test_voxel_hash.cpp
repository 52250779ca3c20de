// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/voxel_hash.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace {

using pcl_terrain::VoxelHash;

int
bruteForceCount(const std::vector<Eigen::Vector3f>& positions, const std::vector<int>& ids,
                const Eigen::Vector3f& query, int self, float max_squared_distance)
{
  int count = 0;
  for (std::size_t i = 0; i < positions.size(); ++i)
    count += ids[i] != self && (positions[i] - query).squaredNorm() <= max_squared_distance ? 1 : 0;
  return count;
}

struct HashCase {
  int points;
  float extent; // cube side of the point cloud, metres
  float radius;
};

std::ostream&
operator<<(std::ostream& out, const HashCase& c)
{
  return out << c.points << " points in " << c.extent << " m, r = " << c.radius;
}

class VoxelHashRandom : public ::testing::TestWithParam<HashCase> {};

// Dense clouds (many points per cube) and sparse ones (a table of few buckets for points far
// apart, so that the cubes around a query collide in one bucket) against brute force.
TEST_P(VoxelHashRandom, CountsEqualBruteForce)
{
  const HashCase c = GetParam();
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> coordinate(-0.5f * c.extent, 0.5f * c.extent);
  std::vector<Eigen::Vector3f> positions;
  std::vector<int> ids;
  for (int i = 0; i < c.points; ++i) {
    positions.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    ids.push_back(100 + i);
  }
  // Duplicates and points at exactly the radius along an axis.
  positions.push_back(positions[0]);
  ids.push_back(7);
  positions.push_back(positions[0] + Eigen::Vector3f(c.radius, 0.0f, 0.0f));
  ids.push_back(8);
  const VoxelHash hash(positions, ids, c.radius);
  const float r2 = c.radius * c.radius;
  std::uniform_real_distribution<float> jitter(-c.radius, c.radius);
  for (std::size_t q = 0; q < positions.size(); ++q) {
    // The points themselves (not counting themselves) and positions near them.
    for (const Eigen::Vector3f& query : {positions[q], Eigen::Vector3f(positions[q] + Eigen::Vector3f(jitter(rng), jitter(rng), jitter(rng)))}) {
      const int self = static_cast<int>(q % 2 == 0 ? ids[q] : -1);
      const int expected = bruteForceCount(positions, ids, query, self, r2);
      ASSERT_EQ(hash.countWithin(query, self, 1 << 30), expected) << "query " << q;
      ASSERT_EQ(hash.countWithin(query, self, 2), std::min(expected, 2)) << "query " << q;
      // A tighter limit on the squared distance counts fewer, never more.
      ASSERT_EQ(hash.countWithinSquared(query, self, 1 << 30, 0.5f * r2),
                bruteForceCount(positions, ids, query, self, 0.5f * r2));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Clouds,
                         VoxelHashRandom,
                         ::testing::Values(HashCase{3000, 2.0f, 0.15f}, HashCase{500, 1.0f, 0.3f},
                                           HashCase{12, 1000.0f, 0.5f}, HashCase{40, 50.0f, 2.0f},
                                           HashCase{2000, 10000.0f, 0.15f}, HashCase{1, 1.0f, 0.1f}));

TEST(VoxelHash, FarPointsBeyondTheCubeIndexRangeAreStillCountedExactly)
{
  // Cube indices of these points do not fit in 32 bits; they are clamped, not undefined.
  const std::vector<Eigen::Vector3f> positions{{1e12f, 0.0f, 0.0f}, {1e12f, 0.0f, 0.0f}, {-1e12f, 5e11f, 0.0f},
                                               {0.0f, 0.0f, 0.0f}, {0.1f, 0.0f, 0.0f}};
  const VoxelHash hash(positions, {0, 1, 2, 3, 4}, 0.15f);
  EXPECT_EQ(hash.countWithin(positions[0], 0, 10), 1);
  EXPECT_EQ(hash.countWithin(positions[2], 2, 10), 0);
  EXPECT_EQ(hash.countWithin(positions[3], 3, 10), 1);
}

TEST(VoxelHash, EmptyHashFindsNothing)
{
  const VoxelHash hash({}, {}, 0.15f);
  EXPECT_EQ(hash.countWithin(Eigen::Vector3f::Zero(), -1, 10), 0);
}

TEST(VoxelHash, InvalidArgumentsAreNamed)
{
  const std::vector<Eigen::Vector3f> one{Eigen::Vector3f::Zero()};
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { VoxelHash(one, {0}, 0.0f); })
                .find("radius = 0"),
            std::string::npos);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { VoxelHash(one, {0, 1}, 0.1f); })
                .find("1 positions but 2 ids"),
            std::string::npos);
}

} // namespace
