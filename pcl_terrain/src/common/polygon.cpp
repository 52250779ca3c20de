// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>

namespace pcl_terrain {

bool
segmentsIntersect(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c, const Eigen::Vector2f& d)
{
  const float d1 = cross2d(b - a, c - a), d2 = cross2d(b - a, d - a);
  const float d3 = cross2d(d - c, a - c), d4 = cross2d(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on_segment = [](const Eigen::Vector2f& p, const Eigen::Vector2f& q, const Eigen::Vector2f& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) || (d3 == 0 && on_segment(c, d, a)) ||
         (d4 == 0 && on_segment(c, d, b));
}

Eigen::AlignedBox2f
polygonBounds(const Polygon2f& polygon)
{
  Eigen::AlignedBox2f bounds;
  for (const Eigen::Vector2f& v : polygon)
    bounds.extend(v);
  return bounds;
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

bool
boxInPolygon(const Polygon2f& polygon, const Eigen::AlignedBox2f& box)
{
  using Box = Eigen::AlignedBox2f;
  const std::array<Eigen::Vector2f, 4> corners = {box.corner(Box::BottomLeft), box.corner(Box::BottomRight),
                                                  box.corner(Box::TopRight), box.corner(Box::TopLeft)};
  for (const Eigen::Vector2f& c : corners)
    if (!pointInPolygon(polygon, c.x(), c.y()))
      return false;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k)
      if (segmentsIntersect(polygon[i], polygon[(i + 1) % polygon.size()], corners[k], corners[(k + 1) % 4]))
        return false;
  return true;
}

namespace {

bool
lexicographicLess(const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

/** Orientation of p against the directed line from a to b: > 0 left (above for a rightward
 * line), < 0 right, 0 on it. In double, so that float inputs of similar magnitude are exact. */
double
orientation(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& p)
{
  return (static_cast<double>(b.x()) - a.x()) * (static_cast<double>(p.y()) - a.y()) -
         (static_cast<double>(b.y()) - a.y()) * (static_cast<double>(p.x()) - a.x());
}

/** An edge with its lexicographically smaller end first, as the sweep meets it. */
struct SweepEdge {
  Eigen::Vector2f left;
  Eigen::Vector2f right;
};

/** The order of edges along the sweep line, bottom first. Both edges are active, i.e. cut the
 * sweep line; the one that started later is located against the other by its left end (or, if
 * that lies on the other's line, its right end), collinear edges by index. Consistent as long as
 * no two active edges cross, which holds until the sweep reports a crossing. */
struct BelowOnSweepLine {
  const std::vector<SweepEdge>* edges;

  bool
  operator()(std::size_t a, std::size_t b) const
  {
    if (a == b)
      return false;
    const SweepEdge& ea = (*edges)[a];
    const SweepEdge& eb = (*edges)[b];
    const bool a_later = !lexicographicLess(ea.left, eb.left);
    const SweepEdge& fixed = a_later ? eb : ea;
    const SweepEdge& located = a_later ? ea : eb;
    double side = orientation(fixed.left, fixed.right, located.left);
    if (side == 0.0)
      side = orientation(fixed.left, fixed.right, located.right);
    if (side == 0.0)
      return a < b;
    // side > 0: the located edge is above the fixed one.
    return a_later ? side < 0.0 : side > 0.0;
  }
};

bool
hasRepeatedVertex(const Polygon2f& polygon)
{
  std::vector<std::size_t> order(polygon.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return lexicographicLess(polygon[a], polygon[b]); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (polygon[order[k - 1]] == polygon[order[k]])
      return true;
  return false;
}

/** Whether the boundary turns back on itself at a vertex (its two edges overlap along a line).
 * Then the vertex's neighbour lies on the other edge, where the next edge touches it: never
 * simple, and the one case in which edges adjacent along the polygon share more than a vertex. */
bool
hasSpike(const Polygon2f& polygon)
{
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f in = polygon[i] - polygon[(i + n - 1) % n], out = polygon[(i + 1) % n] - polygon[i];
    if (cross2d(in, out) == 0.0f && in.dot(out) < 0.0f)
      return true;
  }
  return false;
}

} // namespace

bool
isSimplePolygon(const Polygon2f& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
    return false;
  float area = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
    area += cross2d(polygon[i], polygon[(i + 1) % n]);
  if (std::abs(area) < 1e-9f || hasRepeatedVertex(polygon) || hasSpike(polygon))
    return false;

  // Now edges that are neighbours along the polygon meet in their shared vertex only, which the
  // sweep must not report; any other contact is a fault.
  auto adjacent = [n](std::size_t i, std::size_t j) { return (i + 1) % n == j || (j + 1) % n == i; };
  auto cross = [&](std::size_t i, std::size_t j) {
    return !adjacent(i, j) && segmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]);
  };

  std::vector<SweepEdge> edges(n);
  struct Event {
    Eigen::Vector2f point;
    std::size_t edge;
    bool starts;
  };
  std::vector<Event> events;
  events.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = polygon[i];
    const Eigen::Vector2f& b = polygon[(i + 1) % n];
    edges[i] = lexicographicLess(a, b) ? SweepEdge{a, b} : SweepEdge{b, a};
    events.push_back({edges[i].left, i, true});
    events.push_back({edges[i].right, i, false});
  }
  // At one point, ends before starts: the edges that meet there are polygon neighbours (no
  // repeated vertex), and removing the ending ones first keeps the order of the active set valid.
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.point != b.point)
      return lexicographicLess(a.point, b.point);
    return !a.starts && b.starts;
  });

  using ActiveSet = std::set<std::size_t, BelowOnSweepLine>;
  ActiveSet active(BelowOnSweepLine{&edges});
  std::vector<ActiveSet::iterator> position(n, active.end());
  for (const Event& event : events) {
    if (event.starts) {
      const auto it = active.insert(event.edge).first;
      position[event.edge] = it;
      if (it != active.begin() && cross(*std::prev(it), event.edge))
        return false;
      if (std::next(it) != active.end() && cross(*std::next(it), event.edge))
        return false;
    }
    else {
      const auto it = position[event.edge];
      const bool has_below = it != active.begin(), has_above = std::next(it) != active.end();
      if (has_below && has_above && cross(*std::prev(it), *std::next(it)))
        return false;
      active.erase(it);
    }
  }
  return true;
}

} // namespace pcl_terrain
