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

/** \brief Even–odd point-in-polygon test.
 * \details Points exactly on an edge may fall either side; callers needing a closed test use
 * segmentsIntersect on the edges.
 * \param[in] polygon the polygon (fewer than 3 vertices: nothing is inside)
 * \param[in] x, y the point
 * \ingroup common
 */
bool
pointInPolygon(const Polygon2f& polygon, float x, float y);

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
