// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>

namespace pcl_terrain {

namespace {

/** One step of Sutherland–Hodgman: keeps the part of `in` where sign · p[axis] >= sign · bound. */
void
clipToHalfPlane(const Polygon2f& in, int axis, float bound, float sign, Polygon2f& out)
{
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = in[i];
    const Eigen::Vector2f& b = in[(i + 1) % n];
    const float da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0.0f)
      out.push_back(a);
    // Strictly on opposite sides: a vertex on the edge is kept as it is, never doubled.
    if ((da > 0.0f && db < 0.0f) || (da < 0.0f && db > 0.0f)) {
      Eigen::Vector2f crossing = a + (b - a) * (da / (da - db));
      crossing[axis] = bound; // exactly on the edge, so that the next edges see no rounding
      out.push_back(crossing);
    }
  }
}

} // namespace

void
clipToBox(const Polygon2f& polygon, const Eigen::AlignedBox2f& box, Polygon2f& clipped)
{
  // Two buffers alternate between the four edges; the scratch one lives on so that the
  // projection of a whole grid (thousands of clips per frame) allocates nothing.
  thread_local Polygon2f scratch;
  clipToHalfPlane(polygon, 0, box.min().x(), 1.0f, clipped);
  clipToHalfPlane(clipped, 1, box.min().y(), 1.0f, scratch);
  clipToHalfPlane(scratch, 0, box.max().x(), -1.0f, clipped);
  clipToHalfPlane(clipped, 1, box.max().y(), -1.0f, scratch);
  clipped.swap(scratch);
}

Polygon2f
clipToBox(const Polygon2f& polygon, const Eigen::AlignedBox2f& box)
{
  Polygon2f clipped;
  clipToBox(polygon, box, clipped);
  return clipped;
}

float
signedArea(const Polygon2f& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
    return 0.0f;
  // Relative to the first vertex, so that the products stay small far from the origin.
  const Eigen::Vector2f& o = polygon[0];
  float twice_area = 0.0f;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Eigen::Vector2f a = polygon[k] - o, b = polygon[k + 1] - o;
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5f * twice_area;
}

bool
pointInPolygon(const Polygon2f& polygon, float x, float y)
{
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2f& a = polygon[i];
    const Eigen::Vector2f& b = polygon[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

} // namespace pcl_terrain
