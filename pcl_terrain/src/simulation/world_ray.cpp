// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/simulation/world.h>

#include <algorithm>
#include <cmath>
#include <limits>

// Rays against the world: the ground (elevation planes and their steps) and the obstacles.

namespace pcl_terrain::simulation {

namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();
// Steps lower than this between elevations are rounding, not faces.
constexpr float step_tolerance_m = 1e-4f;

/** Distance along the ray to a box obstacle (rotated by yaw), with the outward normal. */
float
intersectBox(const Obstacle& box, const Eigen::Vector2f& cos_sin, const Eigen::Vector3f& origin,
             const Eigen::Vector3f& direction, Eigen::Vector3f& normal)
{
  const float c = cos_sin.x(), s = cos_sin.y();
  // Into the box frame: rotate by −yaw about the centre.
  const Eigen::Vector3f o(c * (origin.x() - box.centre.x()) + s * (origin.y() - box.centre.y()),
                          -s * (origin.x() - box.centre.x()) + c * (origin.y() - box.centre.y()), origin.z());
  const Eigen::Vector3f d(c * direction.x() + s * direction.y(), -s * direction.x() + c * direction.y(), direction.z());
  const Eigen::Vector3f lo(-0.5f * box.size.x(), -0.5f * box.size.y(), box.z_min_m);
  const Eigen::Vector3f hi(0.5f * box.size.x(), 0.5f * box.size.y(), box.z_max_m);
  float near = 0.0f, far = infinity;
  int near_axis = -1;
  float near_sign = 0.0f;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-12f) {
      if (o[axis] < lo[axis] || o[axis] > hi[axis])
        return infinity;
      continue;
    }
    float t0 = (lo[axis] - o[axis]) / d[axis];
    float t1 = (hi[axis] - o[axis]) / d[axis];
    float sign = -1.0f;
    if (t0 > t1) {
      std::swap(t0, t1);
      sign = 1.0f;
    }
    if (t0 > near) {
      near = t0;
      near_axis = axis;
      near_sign = sign;
    }
    far = std::min(far, t1);
    if (near > far)
      return infinity;
  }
  if (near_axis < 0)
    return infinity; // the origin is inside the box: seen from inside, a solid shows nothing
  Eigen::Vector3f n_box = Eigen::Vector3f::Zero();
  n_box[near_axis] = near_sign;
  normal = Eigen::Vector3f(c * n_box.x() - s * n_box.y(), s * n_box.x() + c * n_box.y(), n_box.z());
  return near;
}

/** Distance along the ray to a vertical cylinder with caps, with the outward normal. */
float
intersectCylinder(const Obstacle& cylinder, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                  Eigen::Vector3f& normal)
{
  const float radius = cylinder.size.x();
  const float ox = origin.x() - cylinder.centre.x(), oy = origin.y() - cylinder.centre.y();
  float best = infinity;
  const float a = direction.x() * direction.x() + direction.y() * direction.y();
  if (a > 1e-12f) {
    const float b = 2.0f * (ox * direction.x() + oy * direction.y());
    const float c = ox * ox + oy * oy - radius * radius;
    const float disc = b * b - 4.0f * a * c;
    if (disc >= 0.0f && c > 0.0f) {
      const float t = (-b - std::sqrt(disc)) / (2.0f * a);
      const float z = origin.z() + t * direction.z();
      if (t > 0.0f && z >= cylinder.z_min_m && z <= cylinder.z_max_m) {
        best = t;
        normal = Eigen::Vector3f(ox + t * direction.x(), oy + t * direction.y(), 0.0f) / radius;
      }
    }
  }
  for (const float cap : {cylinder.z_max_m, cylinder.z_min_m}) {
    if (std::abs(direction.z()) < 1e-12f)
      break;
    const bool top = cap == cylinder.z_max_m;
    if ((top && origin.z() <= cap) || (!top && origin.z() >= cap))
      continue;
    const float t = (cap - origin.z()) / direction.z();
    const float px = ox + t * direction.x(), py = oy + t * direction.y();
    if (t > 0.0f && t < best && px * px + py * py <= radius * radius) {
      best = t;
      normal = Eigen::Vector3f(0.0f, 0.0f, top ? 1.0f : -1.0f);
    }
  }
  return best;
}

float
intersectObstacle(const Obstacle& obstacle, const Eigen::Vector2f& cos_sin, const Eigen::Vector3f& origin,
                  const Eigen::Vector3f& direction, Eigen::Vector3f& normal)
{
  return obstacle.shape == Shape::box ? intersectBox(obstacle, cos_sin, origin, direction, normal)
                                      : intersectCylinder(obstacle, origin, direction, normal);
}

} // namespace

float
World::aboveObstacles(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const
{
  // A rising ray above the tallest obstacle meets none further on.
  return direction.z() > 0.0f ? std::max(0.0f, (obstacle_top_ - origin.z()) / direction.z()) : infinity;
}

float
World::intersectGround(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m,
                       Eigen::Vector3f& normal) const
{
  normal = Eigen::Vector3f::UnitZ();
  if (elevations.empty()) {
    if (direction.z() < 0.0f && origin.z() > 0.0f) {
      const float t = -origin.z() / direction.z();
      if (t <= max_range_m)
        return t;
    }
    return infinity;
  }
  // Only where the ray is between the lowest and the highest ground can it meet the ground.
  // (With a margin, so that rounding cannot put a hit on the highest ground just outside.)
  const float top = ground_max_ + 0.01f, bottom = ground_min_ - 0.01f;
  float t0 = 0.0f, t1 = max_range_m;
  if (direction.z() < 0.0f) {
    t0 = std::max(t0, (origin.z() - top) / -direction.z());
    t1 = std::min(t1, (origin.z() - bottom) / -direction.z());
  }
  else if (direction.z() > 0.0f) {
    t1 = std::min(t1, (top - origin.z()) / direction.z());
  }
  if (!(t1 >= t0))
    return infinity;
  // The ground along the ray is piecewise planar between crossings of elevation edges: collect
  // them, then solve plane by plane; a crossing into ground above the ray is a step's face.
  const Eigen::Vector2f o = origin.head<2>(), d = direction.head<2>();
  const Eigen::Vector2f p0 = o + t0 * d, p1 = o + t1 * d;
  const Eigen::Vector2f seg_lo = p0.cwiseMin(p1), seg_hi = p0.cwiseMax(p1);
  struct Crossing {
    float t;
    Eigen::Vector2f edge_normal;
  };
  std::vector<Crossing> crossings;
  for (std::size_t e = 0; e < elevations.size(); ++e) {
    if (!elevation_bounds_[e].intersects(Eigen::AlignedBox2f(seg_lo, seg_hi)))
      continue;
    const std::vector<Eigen::Vector2f>& polygon = elevations[e].polygon;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2f a = polygon[i], edge = polygon[(i + 1) % polygon.size()] - a;
      const float denominator = cross2d(d, edge);
      if (std::abs(denominator) < 1e-12f)
        continue;
      const float t = cross2d(a - o, edge) / denominator;
      const float u = cross2d(a - o, d) / denominator;
      if (t > t0 && t < t1 && u >= 0.0f && u <= 1.0f)
        crossings.push_back({t, Eigen::Vector2f(edge.y(), -edge.x()).normalized()});
    }
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) { return a.t < b.t; });
  auto plane = [&](float t, float& height, Eigen::Vector2f& slope) {
    const Eigen::Vector2f p = o + t * d;
    const int e = elevationAt(p.x(), p.y());
    height = e < 0 ? 0.0f : elevations[static_cast<std::size_t>(e)].heightAt(p.x(), p.y());
    slope = e < 0 ? Eigen::Vector2f::Zero() : elevations[static_cast<std::size_t>(e)].slope;
  };
  float a = t0;
  for (std::size_t k = 0; k <= crossings.size(); ++k) {
    const float b = k < crossings.size() ? crossings[k].t : t1;
    float height;
    Eigen::Vector2f slope;
    plane(0.5f * (a + b), height, slope);
    // Height of the ray above this piece's plane, linear in t: f(t) = f_mid + rate · (t − mid).
    const float mid = 0.5f * (a + b);
    const float f_mid = origin.z() + mid * direction.z() - height;
    const float rate = direction.z() - slope.dot(d);
    const float f_a = f_mid + rate * (a - mid);
    if (k > 0 && f_a < -step_tolerance_m) {
      // Entering ground that is above the ray: the vertical face of a step.
      const Eigen::Vector2f n = crossings[k - 1].edge_normal;
      normal = Eigen::Vector3f(n.x(), n.y(), 0.0f) * (n.dot(d) > 0.0f ? -1.0f : 1.0f);
      return a;
    }
    if (k > 0 && f_a <= 0.0f) {
      // Onto a joint without a step (a ramp meeting a plateau), within rounding.
      normal = Eigen::Vector3f(-slope.x(), -slope.y(), 1.0f).normalized();
      return a;
    }
    if (rate < 0.0f && f_a >= 0.0f) {
      const float t = mid - f_mid / rate;
      if (t <= b) {
        normal = Eigen::Vector3f(-slope.x(), -slope.y(), 1.0f).normalized();
        return std::max(t, a);
      }
    }
    a = b;
  }
  return infinity;
}

WorldHit
World::castRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m) const
{
  WorldHit hit;
  hit.range = infinity;
  // The ground first: obstacles behind it need not be tested, which spares most of the grid walk.
  Eigen::Vector3f ground_normal = Eigen::Vector3f::UnitZ();
  const float ground = intersectGround(origin, direction, max_range_m, ground_normal);
  const float limit = std::min({max_range_m, ground, aboveObstacles(origin, direction)});
  traverse(origin, direction, limit, [&](const std::vector<int>& candidates) {
    for (const int o : candidates) {
      Eigen::Vector3f normal;
      const float t = intersectObstacle(obstacles[static_cast<std::size_t>(o)], yaw_cos_sin_[static_cast<std::size_t>(o)], origin, direction, normal);
      if (t < hit.range && t <= limit) {
        hit.range = t;
        hit.obstacle = o;
        hit.normal = normal;
      }
    }
    return hit.range;
  });
  if (hit.obstacle < 0) {
    if (ground == infinity)
      return hit;
    hit.range = ground;
    hit.normal = ground_normal;
  }
  hit.point = origin + hit.range * direction;
  if (hit.obstacle >= 0) {
    hit.label = obstacleLabel();
    hit.object_class = objectClassOf(hit.obstacle);
  }
  else {
    // On a step's face the class is that of the raised side, just behind the face.
    const Eigen::Vector2f at = hit.normal.z() < 0.5f ? Eigen::Vector2f(hit.point.head<2>() - 0.005f * hit.normal.head<2>())
                                                     : Eigen::Vector2f(hit.point.head<2>());
    hit.region = regionAt(at.x(), at.y());
    hit.label = hit.region < 0 ? default_class : regions[static_cast<std::size_t>(hit.region)].class_index;
  }
  return hit;
}

bool
World::occluded(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m) const
{
  bool blocked = false;
  const float limit = std::min(max_range_m, aboveObstacles(origin, direction));
  traverse(origin, direction, limit, [&](const std::vector<int>& candidates) {
    Eigen::Vector3f normal;
    for (const int o : candidates)
      if (intersectObstacle(obstacles[static_cast<std::size_t>(o)], yaw_cos_sin_[static_cast<std::size_t>(o)], origin, direction, normal) < limit) {
        blocked = true;
        return 0.0f;
      }
    return infinity;
  });
  return blocked;
}
} // namespace pcl_terrain::simulation
