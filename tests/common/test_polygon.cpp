// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace {

using pcl_terrain::Polygon2f;

std::string
text(const Polygon2f& polygon)
{
  std::ostringstream out;
  for (const Eigen::Vector2f& v : polygon)
    out << "(" << v.x() << ", " << v.y() << ") ";
  return out.str();
}

/** The definition, pair by pair: the oracle of the sweep. */
bool
bruteForceSimple(const Polygon2f& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
    return false;
  float area = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
    area += pcl_terrain::cross2d(polygon[i], polygon[(i + 1) % n]);
  if (std::abs(area) < 1e-9f)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j])
        return false;
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent &&
          pcl_terrain::segmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
        return false;
    }
  return true;
}

/** A star-shaped polygon around the origin: simple by construction. */
Polygon2f
starPolygon(std::size_t n, std::mt19937& rng)
{
  std::uniform_real_distribution<float> radius(1.0f, 2.0f);
  Polygon2f polygon;
  for (std::size_t i = 0; i < n; ++i) {
    const float angle = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
    const float r = radius(rng);
    polygon.emplace_back(r * std::cos(angle), r * std::sin(angle));
  }
  return polygon;
}

/** A comb of `teeth` long thin teeth: most edges are long and near each other, the worst case
 * for bucketing edges in a grid. */
Polygon2f
combPolygon(int teeth)
{
  Polygon2f polygon;
  for (int t = 0; t < teeth; ++t) {
    const auto x = static_cast<float>(2 * t);
    polygon.emplace_back(x, 0.0f);
    polygon.emplace_back(x, 100.0f);
    polygon.emplace_back(x + 1.0f, 100.0f);
    polygon.emplace_back(x + 1.0f, 1.0f);
  }
  polygon.emplace_back(static_cast<float>(2 * teeth), 1.0f);
  polygon.emplace_back(static_cast<float>(2 * teeth), -1.0f);
  polygon.emplace_back(0.0f, -1.0f);
  return polygon;
}

TEST(IsSimplePolygon, HandCases)
{
  EXPECT_TRUE(pcl_terrain::isSimplePolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}})); // bow tie
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {1, 0}, {2, 0}}));         // no area
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {1, 0}}));
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {2, 0}, {2, 2}, {0, 0}, {0, 2}, {-1, 1}})); // repeated vertex
  // A vertex touching a non-adjacent edge, and a vertical edge touched from the side.
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));
  EXPECT_FALSE(pcl_terrain::isSimplePolygon({{0, 0}, {2, 0}, {2, 4}, {0, 4}, {0, 3}, {2, 2}, {0, 1}}));
  EXPECT_TRUE(pcl_terrain::isSimplePolygon({{0, 0}, {2, 0}, {2, 4}, {0, 4}, {0, 3}, {1.5f, 2}, {0, 1}}));
}

TEST(IsSimplePolygon, AgreesWithBruteForceOnLatticePolygons)
{
  // Small integer coordinates: collinear edges, touching vertices and vertical edges galore, all
  // computed exactly.
  std::mt19937 rng{42};
  std::uniform_int_distribution<int> coordinate(0, 4), size(3, 9);
  int simple = 0, not_simple = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Polygon2f polygon(static_cast<std::size_t>(size(rng)));
    for (Eigen::Vector2f& v : polygon)
      v = Eigen::Vector2f(static_cast<float>(coordinate(rng)), static_cast<float>(coordinate(rng)));
    const bool expected = bruteForceSimple(polygon);
    ASSERT_EQ(pcl_terrain::isSimplePolygon(polygon), expected) << "trial " << trial << ": " << text(polygon);
    (expected ? simple : not_simple)++;
  }
  // Both verdicts were exercised many times.
  EXPECT_GT(simple, 1000);
  EXPECT_GT(not_simple, 1000);
}

TEST(IsSimplePolygon, AgreesWithBruteForceOnPerturbedStars)
{
  std::mt19937 rng{42};
  std::uniform_int_distribution<std::size_t> size(3, 60);
  std::uniform_real_distribution<float> jitter(-1.5f, 1.5f);
  int simple = 0, not_simple = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    Polygon2f polygon = starPolygon(size(rng), rng);
    // Move a vertex or two far enough to cross other edges in about half the cases.
    for (int k = 0; k < trial % 3; ++k)
      polygon[rng() % polygon.size()] += Eigen::Vector2f(jitter(rng), jitter(rng));
    const bool expected = bruteForceSimple(polygon);
    ASSERT_EQ(pcl_terrain::isSimplePolygon(polygon), expected) << "trial " << trial << ": " << text(polygon);
    (expected ? simple : not_simple)++;
  }
  EXPECT_GT(simple, 1000);
  EXPECT_GT(not_simple, 500);
}

TEST(IsSimplePolygon, HundredThousandVerticesInMilliseconds)
{
  std::mt19937 rng{42};
  Polygon2f star = starPolygon(100000, rng);
  EXPECT_TRUE(pcl_terrain::isSimplePolygon(star));
  std::swap(star[10], star[50000]); // two spikes across the middle
  EXPECT_FALSE(pcl_terrain::isSimplePolygon(star));

  Polygon2f comb = combPolygon(25000);
  ASSERT_GE(comb.size(), 100000u);
  EXPECT_TRUE(pcl_terrain::isSimplePolygon(comb));
  comb[4 * 12345 + 1].x() += 3.0f; // one tooth's tip leans over its neighbour
  EXPECT_FALSE(pcl_terrain::isSimplePolygon(comb));
}

TEST(SegmentsIntersect, CrossingTouchingAndApart)
{
  EXPECT_TRUE(pcl_terrain::segmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  EXPECT_TRUE(pcl_terrain::segmentsIntersect({0, 0}, {2, 0}, {1, 0}, {1, 5}));  // end on the other
  EXPECT_TRUE(pcl_terrain::segmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));  // collinear overlap
  EXPECT_FALSE(pcl_terrain::segmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0})); // collinear, apart
  EXPECT_FALSE(pcl_terrain::segmentsIntersect({0, 0}, {2, 0}, {1, 0.1f}, {1, 5}));
}

TEST(PointInPolygon, TriangleInsideAndOutside)
{
  EXPECT_TRUE(pcl_terrain::pointInPolygon({{0, 0}, {4, 0}, {0, 4}}, 1.0f, 1.0f));
  EXPECT_FALSE(pcl_terrain::pointInPolygon({{0, 0}, {4, 0}, {0, 4}}, 3.0f, 3.0f));
  EXPECT_FALSE(pcl_terrain::pointInPolygon({}, 0.0f, 0.0f));
}

TEST(BoxInPolygon, InsideCrossingAndOnTheBoundary)
{
  const Polygon2f square{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  EXPECT_TRUE(pcl_terrain::boxInPolygon(square, Eigen::AlignedBox2f(Eigen::Vector2f(1, 1), Eigen::Vector2f(2, 2))));
  EXPECT_FALSE(pcl_terrain::boxInPolygon(square, Eigen::AlignedBox2f(Eigen::Vector2f(3, 3), Eigen::Vector2f(5, 5))));
  EXPECT_FALSE(pcl_terrain::boxInPolygon(square, Eigen::AlignedBox2f(Eigen::Vector2f(0, 1), Eigen::Vector2f(1, 2))));
  // A notch reaching into the box from outside, corners all inside.
  const Polygon2f notched{{0, 0}, {4, 0}, {4, 4}, {2.5f, 4}, {1.5f, 1.5f}, {1.5f, 4}, {0, 4}};
  EXPECT_FALSE(pcl_terrain::boxInPolygon(notched, Eigen::AlignedBox2f(Eigen::Vector2f(1, 1), Eigen::Vector2f(3, 3))));
}

TEST(PolygonBounds, MinAndMaxOfTheVertices)
{
  const Eigen::AlignedBox2f b = pcl_terrain::polygonBounds({{1, -2}, {3, 5}, {-4, 0}});
  EXPECT_EQ(b.min(), Eigen::Vector2f(-4, -2));
  EXPECT_EQ(b.max(), Eigen::Vector2f(3, 5));
  EXPECT_TRUE(pcl_terrain::polygonBounds({}).isEmpty());
}

} // namespace
