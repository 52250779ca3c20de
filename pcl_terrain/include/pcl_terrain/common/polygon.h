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

// ---------------------------------------------------------------------------------------------
// Clipping and area (§6.3.1): how much of a map cell a projected grid cell covers.
// ---------------------------------------------------------------------------------------------

/** \brief Clips a convex polygon against an axis-aligned box (Sutherland & Hodgman 1974, §6.3.1).
 * \details The polygon is clipped against the four extended edges of the box in turn (Fig. 6.3):
 * vertices outside an edge are dropped and the crossings of that edge are added. The result keeps
 * the polygon's orientation; it is empty when the polygon misses the box, and may be degenerate
 * (zero area) when they only touch. Any simple polygon may be clipped, but a concave one can
 * give a result with edges along the box that the true intersection does not have (its area is
 * still right).
 * \param[in] polygon vertices in order (either orientation), not repeated at the end
 * \param[in] box the clip rectangle
 * \param[out] clipped the clipped polygon (its capacity is reused: no allocation in a loop)
 * \code
 * pcl_terrain::Polygon2f piece;
 * pcl_terrain::clipToBox(quad, Eigen::AlignedBox2f(lo, hi), piece);
 * const float covered = std::abs(pcl_terrain::signedArea(piece));
 * \endcode
 * \ingroup common
 */
void
clipToBox(const Polygon2f& polygon, const Eigen::AlignedBox2f& box, Polygon2f& clipped);

/** \brief clipToBox() returning the clipped polygon. \ingroup common */
Polygon2f
clipToBox(const Polygon2f& polygon, const Eigen::AlignedBox2f& box);

/** \brief The shoelace area of a polygon (Eq. 6.3): positive when its vertices run
 * counter-clockwise, negative clockwise, 0 for fewer than three vertices.
 * \ingroup common
 */
float
signedArea(const Polygon2f& polygon);

} // namespace pcl_terrain
