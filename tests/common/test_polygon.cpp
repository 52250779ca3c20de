// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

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

TEST(PointInPolygon, InsideOutsideOfATriangle)
{
  const Polygon2f triangle{{0, 0}, {2, 0}, {0, 2}};
  EXPECT_TRUE(pcl_terrain::pointInPolygon(triangle, 0.5f, 0.5f));
  EXPECT_FALSE(pcl_terrain::pointInPolygon(triangle, 1.5f, 1.5f));
  EXPECT_FALSE(pcl_terrain::pointInPolygon(Polygon2f{}, 0.0f, 0.0f));
}

} // namespace
