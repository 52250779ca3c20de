// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace pcl_terrain {

/** \brief A closed 2-D polygon: its vertices in order (either orientation), the last joined to the
 * first. Metres in whatever frame the caller uses.
 * \ingroup common
 */
using Polygon2f = std::vector<Eigen::Vector2f>;

/** \brief The z component of the cross product of two 2-D vectors: a.x · b.y − a.y · b.x
 * (positive when b is counter-clockwise of a).
 * \ingroup common
 */
inline float
cross2d(const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/** \brief Whether the closed segments ab and cd intersect; touching (an end point on the other
 * segment, collinear overlap) counts.
 * \ingroup common
 */
bool
segmentsIntersect(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
                  const Eigen::Vector2f& d);

/** \brief The axis-aligned bounding box of the vertices (empty for no vertex).
 * \ingroup common
 */
Eigen::AlignedBox2f
polygonBounds(const Polygon2f& polygon);

/** \brief Even–odd point-in-polygon test.
 * \details Points exactly on an edge may fall either side; callers needing a closed test use
 * segmentsIntersect on the edges.
 * \param[in] polygon the polygon (fewer than 3 vertices: nothing is inside)
 * \param[in] x, y the point
 * \ingroup common
 */
bool
pointInPolygon(const Polygon2f& polygon, float x, float y);

/** \brief Whether the closed box lies inside the polygon: its corners are inside and no polygon
 * edge touches its sides.
 * \details Conservative: a polygon edge on a side of the box gives false.
 * \ingroup common
 */
bool
boxInPolygon(const Polygon2f& polygon, const Eigen::AlignedBox2f& box);

/** \brief Whether a closed polygon is simple: at least 3 vertices, no repeated vertex, non-zero
 * area and no two non-adjacent edges that intersect (touching counts).
 * \details O(n log n): a Shamos–Hoey sweep (Shamos and Hoey, "Geometric intersection problems",
 * FOCS 1976) proposes the pairs of edges that are neighbours along the sweep line, and only
 * those are tested with segmentsIntersect, so a polygon of 100 000 vertices takes milliseconds
 * where the test of every pair took minutes. Same verdict as testing every pair (tests check it
 * against the brute force on random polygons, degenerate lattice ones included).
 * \code
 * const bool ok = pcl_terrain::isSimplePolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}); // true
 * \endcode
 * \ingroup common
 */
bool
isSimplePolygon(const Polygon2f& polygon);

} // namespace pcl_terrain
