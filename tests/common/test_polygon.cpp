// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include "polygon_cases.h"

#include <pcl_terrain/common/polygon.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace {

using pcl_terrain::Polygon2f;
using pcl_terrain_test::bruteForceSimple;
using pcl_terrain_test::combPolygon;
using pcl_terrain_test::starPolygon;

std::string
text(const Polygon2f& polygon)
{
  std::ostringstream out;
  for (const Eigen::Vector2f& v : polygon)
    out << "(" << v.x() << ", " << v.y() << ") ";
  return out.str();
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



using pcl_terrain::clipToBox;
using pcl_terrain::Polygon2f;
using pcl_terrain::signedArea;

const Eigen::AlignedBox2f unit_box(Eigen::Vector2f(0.0f, 0.0f), Eigen::Vector2f(1.0f, 1.0f));

/** A unit square turned by `degrees` about its corner `corner`, counter-clockwise. */
Polygon2f
turnedSquare(float degrees, const Eigen::Vector2f& corner)
{
  const Eigen::Rotation2Df turn(degrees * static_cast<float>(M_PI) / 180.0f);
  Polygon2f square;
  for (const Eigen::Vector2f& v : {Eigen::Vector2f(0, 0), Eigen::Vector2f(1, 0), Eigen::Vector2f(1, 1), Eigen::Vector2f(0, 1)})
    square.push_back(corner + turn * v);
  return square;
}

TEST(SignedArea, ShoelaceOfTriangleAndOrientation)
{
  const Polygon2f triangle{{0, 0}, {2, 0}, {0, 3}};
  EXPECT_FLOAT_EQ(signedArea(triangle), 3.0f);
  EXPECT_FLOAT_EQ(signedArea(Polygon2f{{0, 0}, {0, 3}, {2, 0}}), -3.0f);
  EXPECT_FLOAT_EQ(signedArea(Polygon2f{{0, 0}, {1, 1}}), 0.0f);
  EXPECT_FLOAT_EQ(signedArea(Polygon2f{}), 0.0f);
}

TEST(SignedArea, ExactFarFromTheOrigin)
{
  // 1 km away a 20 cm cell must still weigh 0.04 m²: the float spacing there (6e-5 m) bounds the
  // error, not the products of the shoelace sum.
  Polygon2f cell{{1000.0f, 1000.0f}, {1000.2f, 1000.0f}, {1000.2f, 1000.2f}, {1000.0f, 1000.2f}};
  EXPECT_NEAR(signedArea(cell), 0.04f, 4e-5f);
}

TEST(ClipToBox, SquareOnTheBoxIsUnchanged)
{
  const Polygon2f clipped = clipToBox(turnedSquare(0.0f, {0, 0}), unit_box);
  EXPECT_EQ(clipped.size(), 4u);
  EXPECT_FLOAT_EQ(signedArea(clipped), 1.0f);
}

TEST(ClipToBox, ShiftedSquareOverlapsAQuarter)
{
  const Polygon2f clipped = clipToBox(turnedSquare(0.0f, {0.5f, 0.5f}), unit_box);
  ASSERT_EQ(clipped.size(), 4u);
  EXPECT_FLOAT_EQ(signedArea(clipped), 0.25f);
  for (const Eigen::Vector2f& v : clipped) {
    EXPECT_GE(v.minCoeff(), 0.5f);
    EXPECT_LE(v.maxCoeff(), 1.0f);
  }
}

TEST(ClipToBox, SquareTurned30DegreesAboutACorner)
{
  // Corners (0,0), (c,s), (c−s, s+c), (−s, c) with c = cos 30°, s = sin 30°; inside the unit box
  // remain (0,0), (c, s), (1/√3, 1), (0, 1): twice the area is c + 1/√3 − s/√3 = 2/√3.
  const Polygon2f clipped = clipToBox(turnedSquare(30.0f, {0, 0}), unit_box);
  EXPECT_EQ(clipped.size(), 4u);
  EXPECT_NEAR(signedArea(clipped), 1.0f / std::sqrt(3.0f), 1e-6f);
}

TEST(ClipToBox, SquareTurned45DegreesAboutTheCentreLosesFourCorners)
{
  // The turned square cuts a right triangle of legs 1 − √2/2 off each corner of the box:
  // 1 − 4 · (1 − √2/2)² / 2 = 2√2 − 2, an octagon.
  const Eigen::Vector2f centre(0.5f, 0.5f);
  const Eigen::Rotation2Df turn(static_cast<float>(M_PI) / 4.0f);
  Polygon2f square;
  for (const Eigen::Vector2f& v : {Eigen::Vector2f(-0.5f, -0.5f), Eigen::Vector2f(0.5f, -0.5f), Eigen::Vector2f(0.5f, 0.5f),
                                  Eigen::Vector2f(-0.5f, 0.5f)})
    square.push_back(centre + turn * v);
  const Polygon2f clipped = clipToBox(square, unit_box);
  EXPECT_EQ(clipped.size(), 8u);
  EXPECT_NEAR(signedArea(clipped), 2.0f * std::sqrt(2.0f) - 2.0f, 1e-6f);
}

TEST(ClipToBox, BoxInsidePolygonGivesTheBox)
{
  const Polygon2f big{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  EXPECT_FLOAT_EQ(signedArea(clipToBox(big, unit_box)), 1.0f);
}

TEST(ClipToBox, PolygonInsideBoxIsKept)
{
  const Polygon2f small{{0.2f, 0.2f}, {0.4f, 0.2f}, {0.3f, 0.6f}};
  const Polygon2f clipped = clipToBox(small, unit_box);
  ASSERT_EQ(clipped.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(clipped[i].isApprox(small[i]));
}

TEST(ClipToBox, ClockwisePolygonKeepsItsOrientation)
{
  Polygon2f square = turnedSquare(0.0f, {0.5f, 0.5f});
  std::reverse(square.begin(), square.end());
  EXPECT_FLOAT_EQ(signedArea(clipToBox(square, unit_box)), -0.25f);
}

TEST(ClipToBox, DisjointPolygonIsEmpty)
{
  EXPECT_TRUE(clipToBox(turnedSquare(0.0f, {2.0f, 0.0f}), unit_box).empty());
  EXPECT_TRUE(clipToBox(turnedSquare(30.0f, {-3.0f, -3.0f}), unit_box).empty());
}

TEST(ClipToBox, DegenerateSliversHaveZeroOrTinyArea)
{
  // Touching along an edge: a degenerate piece of zero area.
  EXPECT_FLOAT_EQ(signedArea(clipToBox(turnedSquare(0.0f, {1.0f, 0.0f}), unit_box)), 0.0f);
  // Touching at a corner only.
  EXPECT_FLOAT_EQ(signedArea(clipToBox(turnedSquare(0.0f, {1.0f, 1.0f}), unit_box)), 0.0f);
  // A polygon of collinear vertices.
  EXPECT_FLOAT_EQ(signedArea(clipToBox(Polygon2f{{0.1f, 0.1f}, {0.5f, 0.5f}, {0.9f, 0.9f}}, unit_box)), 0.0f);
  // A sliver 1e-4 wide.
  const Polygon2f sliver{{0.5f, -1.0f}, {0.5001f, -1.0f}, {0.5001f, 2.0f}, {0.5f, 2.0f}};
  EXPECT_NEAR(signedArea(clipToBox(sliver, unit_box)), 0.5001f - 0.5f, 1e-9f);
}

TEST(ClipToBox, ReusedOutputMatchesFreshOutput)
{
  Polygon2f piece{{9, 9}, {9, 9}, {9, 9}, {9, 9}, {9, 9}, {9, 9}};
  pcl_terrain::clipToBox(turnedSquare(30.0f, {0, 0}), unit_box, piece);
  EXPECT_EQ(piece, clipToBox(turnedSquare(30.0f, {0, 0}), unit_box));
}

} // namespace
