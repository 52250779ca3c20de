// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/simulation/world.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::simulation {

namespace {

constexpr float infinity = std::numeric_limits<float>::infinity();
// Steps lower than this between elevations are rounding, not faces.
constexpr float step_tolerance_m = 1e-4f;

float
cross2(const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/** Whether the closed segments ab and cd intersect (touching counts). */
bool
segmentsIntersect(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c, const Eigen::Vector2f& d)
{
  const float d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const float d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on_segment = [](const Eigen::Vector2f& p, const Eigen::Vector2f& q, const Eigen::Vector2f& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a, b, c)) || (d2 == 0 && on_segment(a, b, d)) || (d3 == 0 && on_segment(c, d, a)) ||
         (d4 == 0 && on_segment(c, d, b));
}

/** min x, min y, max x, max y of a polygon. */
Eigen::Vector4f
polygonBounds(const std::vector<Eigen::Vector2f>& polygon)
{
  Eigen::Vector4f bounds(infinity, infinity, -infinity, -infinity);
  for (const Eigen::Vector2f& v : polygon)
    bounds = Eigen::Vector4f(std::min(bounds[0], v.x()), std::min(bounds[1], v.y()), std::max(bounds[2], v.x()),
                             std::max(bounds[3], v.y()));
  return bounds;
}

std::uint32_t
lattice(float value)
{
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(value)));
}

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
valueNoise(float x, float y, std::uint32_t salt)
{
  const float fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::uint32_t>(static_cast<std::int32_t>(fx));
  const auto iy = static_cast<std::uint32_t>(static_cast<std::int32_t>(fy));
  const float u = x - fx, v = y - fy;
  const float su = u * u * (3.0f - 2.0f * u), sv = v * v * (3.0f - 2.0f * v);
  const float a = hashUnit(ix, iy, salt), b = hashUnit(ix + 1, iy, salt);
  const float c = hashUnit(ix, iy + 1, salt), d = hashUnit(ix + 1, iy + 1, salt);
  return (a + (b - a) * su) * (1.0f - sv) + (c + (d - c) * su) * sv;
}

bool
pointInPolygon(const std::vector<Eigen::Vector2f>& polygon, float x, float y)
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
isSimplePolygon(const std::vector<Eigen::Vector2f>& polygon)
{
  const std::size_t n = polygon.size();
  if (n < 3)
    return false;
  float area = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
    area += cross2(polygon[i], polygon[(i + 1) % n]);
  if (std::abs(area) < 1e-9f)
    return false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j])
        return false;
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && segmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
        return false;
    }
  return true;
}

std::vector<std::string>
World::classNames() const
{
  std::vector<std::string> names;
  for (const Material& material : materials)
    names.push_back(material.name);
  names.emplace_back(obstacle_class_name);
  return names;
}

namespace {
constexpr float obstacle_cell_m = 2.0f;

/** Half the extent in x and y of the obstacle's footprint (a long wall covers few cells). */
Eigen::Vector2f
halfExtent(const Obstacle& obstacle, const Eigen::Vector2f& cos_sin)
{
  if (obstacle.shape == Shape::cylinder)
    return Eigen::Vector2f::Constant(obstacle.size.x());
  const float c = std::abs(cos_sin.x()), s = std::abs(cos_sin.y());
  const Eigen::Vector2f h = 0.5f * obstacle.size;
  return {c * h.x() + s * h.y(), s * h.x() + c * h.y()};
}

constexpr float region_cell_m = 1.0f;

/** Whether the closed square [lo, lo + side]² lies inside the polygon: its corners are inside and
 * no polygon edge touches its sides (conservative: a polygon edge on a side gives false). */
bool
squareInPolygon(const std::vector<Eigen::Vector2f>& polygon, const Eigen::Vector2f& lo, float side)
{
  const Eigen::Vector2f corners[4] = {lo, lo + Eigen::Vector2f(side, 0.0f), lo + Eigen::Vector2f(side, side),
                                      lo + Eigen::Vector2f(0.0f, side)};
  for (const Eigen::Vector2f& c : corners)
    if (!pointInPolygon(polygon, c.x(), c.y()))
      return false;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (segmentsIntersect(polygon[i], polygon[(i + 1) % polygon.size()], corners[k], corners[(k + 1) % 4]))
        return false;
  return true;
}
} // namespace

void
World::buildRegionGrid()
{
  region_cells_.clear();
  region_cell_covered_.clear();
  region_grid_cols_ = region_grid_rows_ = 0;
  if (regions.empty())
    return;
  Eigen::Vector2f lo(infinity, infinity), hi(-infinity, -infinity);
  for (const Eigen::Vector4f& b : region_bounds_) {
    lo = lo.cwiseMin(b.head<2>());
    hi = hi.cwiseMax(b.tail<2>());
  }
  region_grid_origin_ = lo;
  region_grid_cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / region_cell_m)));
  region_grid_rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / region_cell_m)));
  const std::size_t cells = static_cast<std::size_t>(region_grid_cols_) * static_cast<std::size_t>(region_grid_rows_);
  region_cells_.assign(cells, {});
  region_cell_covered_.assign(cells, 0);
  for (int row = 0; row < region_grid_rows_; ++row)
    for (int col = 0; col < region_grid_cols_; ++col) {
      const Eigen::Vector2f cell_lo = lo + region_cell_m * Eigen::Vector2f(static_cast<float>(col), static_cast<float>(row));
      const Eigen::Vector2f cell_hi = cell_lo + Eigen::Vector2f::Constant(region_cell_m);
      const std::size_t index = static_cast<std::size_t>(row * region_grid_cols_ + col);
      std::vector<int>& candidates = region_cells_[index];
      // From the top (painted last) down: once a region covers the whole cell, those below never show.
      for (std::size_t r = regions.size(); r-- > 0;) {
        const Eigen::Vector4f& b = region_bounds_[r];
        if (b[0] > cell_hi.x() || b[1] > cell_hi.y() || b[2] < cell_lo.x() || b[3] < cell_lo.y())
          continue;
        candidates.push_back(static_cast<int>(r));
        if (squareInPolygon(regions[r].polygon, cell_lo, region_cell_m)) {
          region_cell_covered_[index] = 1;
          break;
        }
      }
    }
}

void
World::buildObstacleGrid()
{
  grid_cells_.clear();
  grid_cols_ = grid_rows_ = 0;
  yaw_cos_sin_.clear();
  obstacle_top_ = -infinity;
  for (const Obstacle& ob : obstacles) {
    yaw_cos_sin_.emplace_back(std::cos(ob.yaw_rad), std::sin(ob.yaw_rad));
    obstacle_top_ = std::max(obstacle_top_, ob.z_max_m);
  }
  if (obstacles.empty())
    return;
  Eigen::Vector2f lo(infinity, infinity), hi(-infinity, -infinity);
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const Eigen::Vector2f h = halfExtent(obstacles[o], yaw_cos_sin_[o]);
    lo = lo.cwiseMin(obstacles[o].centre - h);
    hi = hi.cwiseMax(obstacles[o].centre + h);
  }
  grid_origin_ = lo;
  grid_cols_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / obstacle_cell_m)));
  grid_rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / obstacle_cell_m)));
  grid_cells_.assign(static_cast<std::size_t>(grid_cols_) * static_cast<std::size_t>(grid_rows_), {});
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const Obstacle& ob = obstacles[o];
    const Eigen::Vector2f h = halfExtent(ob, yaw_cos_sin_[o]);
    const int c0 = std::clamp(static_cast<int>(std::floor((ob.centre.x() - h.x() - lo.x()) / obstacle_cell_m)), 0, grid_cols_ - 1);
    const int c1 = std::clamp(static_cast<int>(std::floor((ob.centre.x() + h.x() - lo.x()) / obstacle_cell_m)), 0, grid_cols_ - 1);
    const int r0 = std::clamp(static_cast<int>(std::floor((ob.centre.y() - h.y() - lo.y()) / obstacle_cell_m)), 0, grid_rows_ - 1);
    const int r1 = std::clamp(static_cast<int>(std::floor((ob.centre.y() + h.y() - lo.y()) / obstacle_cell_m)), 0, grid_rows_ - 1);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col)
        grid_cells_[static_cast<std::size_t>(row * grid_cols_ + col)].push_back(static_cast<int>(o));
  }
}

float
World::aboveObstacles(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const
{
  // A rising ray above the tallest obstacle meets none further on.
  return direction.z() > 0.0f ? std::max(0.0f, (obstacle_top_ - origin.z()) / direction.z()) : infinity;
}

template <typename Visit>
void
World::traverse(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float max_range_m, Visit&& visit) const
{
  if (grid_cells_.empty())
    return;
  const float g = obstacle_cell_m;
  const Eigen::Vector2f lo = grid_origin_;
  const Eigen::Vector2f hi = lo + g * Eigen::Vector2f(static_cast<float>(grid_cols_), static_cast<float>(grid_rows_));
  // Clip the ground track to the grid box (slabs in x and y).
  float t_enter = 0.0f, t_exit = max_range_m;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(direction[axis]) < 1e-9f) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis])
        return;
      continue;
    }
    float t0 = (lo[axis] - origin[axis]) / direction[axis];
    float t1 = (hi[axis] - origin[axis]) / direction[axis];
    if (t0 > t1)
      std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  if (t_enter > t_exit)
    return;
  const Eigen::Vector2f start = origin.head<2>() + t_enter * direction.head<2>();
  int col = std::clamp(static_cast<int>(std::floor((start.x() - lo.x()) / g)), 0, grid_cols_ - 1);
  int row = std::clamp(static_cast<int>(std::floor((start.y() - lo.y()) / g)), 0, grid_rows_ - 1);
  const int step_col = direction.x() > 0.0f ? 1 : -1, step_row = direction.y() > 0.0f ? 1 : -1;
  auto boundary = [&](int axis, int index, int step) {
    if (std::abs(direction[axis]) < 1e-9f)
      return infinity;
    const float edge = lo[axis] + g * static_cast<float>(index + (step > 0 ? 1 : 0));
    return (edge - origin[axis]) / direction[axis];
  };
  float next_col = boundary(0, col, step_col), next_row = boundary(1, row, step_row);
  const float delta_col = std::abs(direction.x()) < 1e-9f ? infinity : g / std::abs(direction.x());
  const float delta_row = std::abs(direction.y()) < 1e-9f ? infinity : g / std::abs(direction.y());
  while (true) {
    const float cell_exit = std::min({next_col, next_row, t_exit});
    const float best = visit(grid_cells_[static_cast<std::size_t>(row * grid_cols_ + col)]);
    if (best <= cell_exit || cell_exit >= t_exit)
      return;
    if (next_col < next_row) {
      col += step_col;
      next_col += delta_col;
      if (col < 0 || col >= grid_cols_)
        return;
    }
    else {
      row += step_row;
      next_row += delta_row;
      if (row < 0 || row >= grid_rows_)
        return;
    }
  }
}

void
World::finalize()
{
  constexpr const char* where = "pcl_terrain::simulation::World::finalize";
  auto checkSimple = [&](const std::vector<Eigen::Vector2f>& polygon, const char* what, std::size_t index) {
    if (!isSimplePolygon(polygon))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << what << " " << index
                                              << ": the polygon is self-intersecting or degenerate; expected a "
                                                 "simple polygon of at least 3 distinct vertices");
  };
  if (materials.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] the world has no terrain classes; expected at least one");
  check::inRange(where, "default_class", default_class, 0, static_cast<int>(materials.size()) - 1);
  for (const Material& m : materials) {
    const std::string p = "materials." + m.name + ".";
    check::inRange(where, p + "reflectance_mean", m.reflectance_mean, 0.001f, 0.999f);
    check::atLeast(where, p + "reflectance_sigma", m.reflectance_sigma, 0.0f);
    check::atLeast(where, p + "patch_sigma", m.patch_sigma, 0.0f);
    check::atLeast(where, p + "incidence_exponent", m.incidence_exponent, 0.0f);
    check::inRange(where, p + "shiny_fraction", m.shiny_fraction, 0.0f, 1.0f);
    check::atLeast(where, p + "amplitude_m", m.amplitude_m, 0.0f);
    check::greater(where, p + "scale_m", m.scale_m, 0.0f);
    check::atLeast(where, p + "density", m.density, 0.0f);
    check::atLeast(where, p + "shake", m.shake, 0.0f);
  }
  region_bounds_.clear();
  patch_reflectance_.clear();
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& region = regions[r];
    check::inRange(where, "regions[" + std::to_string(r) + "].class", region.class_index, 0,
                   static_cast<int>(materials.size()) - 1);
    checkSimple(region.polygon, "region", r);
    region_bounds_.push_back(polygonBounds(region.polygon));
    const Material& m = materials[static_cast<std::size_t>(region.class_index)];
    // A deterministic normal draw (Box–Muller on two hashes) per region.
    const float u1 = std::max(hashUnit(texture_seed, static_cast<std::uint32_t>(r), 11u), 1e-6f);
    const float u2 = hashUnit(texture_seed, static_cast<std::uint32_t>(r), 12u);
    const float z = std::sqrt(-2.0f * std::log(u1)) * std::cos(6.2831853f * u2);
    patch_reflectance_.push_back(std::clamp(m.reflectance_mean + m.patch_sigma * z, 0.01f, 0.99f));
  }
  buildRegionGrid();
  elevation_bounds_.clear();
  ground_min_ = ground_max_ = 0.0f;
  for (std::size_t e = 0; e < elevations.size(); ++e) {
    const Elevation& elevation = elevations[e];
    checkSimple(elevation.polygon, "elevation", e);
    for (const Eigen::Vector2f& v : elevation.polygon) {
      // A plane over a polygon has its extremes at the vertices.
      ground_min_ = std::min(ground_min_, elevation.heightAt(v.x(), v.y()));
      ground_max_ = std::max(ground_max_, elevation.heightAt(v.x(), v.y()));
    }
    elevation_bounds_.push_back(polygonBounds(elevation.polygon));
  }
  obstacle_object_class_.clear();
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const Obstacle& ob = obstacles[o];
    const std::string p = "obstacles[" + std::to_string(o) + "].";
    check::greater(where, p + "size", ob.size.x(), 0.0f);
    if (ob.shape == Shape::box)
      check::greater(where, p + "size", ob.size.y(), 0.0f);
    check::greater(where, p + "z_max", ob.z_max_m, ob.z_min_m);
    check::inRange(where, p + "reflectance", ob.reflectance, 0.001f, 0.999f);
    check::inRange(where, p + "part_of", ob.part_of, -1, static_cast<int>(o) - 1);
    auto it = std::find(object_classes.begin(), object_classes.end(), ob.object_class);
    if (it == object_classes.end())
      it = object_classes.insert(object_classes.end(), ob.object_class);
    obstacle_object_class_.push_back(static_cast<int>(it - object_classes.begin()));
  }
  buildObstacleGrid();
  check::greater(where, "speed_mps", speed_mps, 0.0f);
  if (!(map_max.x() > map_min.x() && map_max.y() > map_min.y())) {
    // No explicit extent: the regions' bounds with a 2 m margin.
    Eigen::Vector2f lo(infinity, infinity), hi(-infinity, -infinity);
    for (const Eigen::Vector4f& b : region_bounds_) {
      lo = lo.cwiseMin(b.head<2>());
      hi = hi.cwiseMax(b.tail<2>());
    }
    for (const Eigen::Vector2f& w : waypoints) {
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    if (!(hi.x() > lo.x() && hi.y() > lo.y())) {
      lo = Eigen::Vector2f(-10.0f, -10.0f);
      hi = Eigen::Vector2f(10.0f, 10.0f);
    }
    map_min = lo - Eigen::Vector2f::Constant(2.0f);
    map_max = hi + Eigen::Vector2f::Constant(2.0f);
  }
}

int
World::regionAt(float x, float y) const
{
  const float gx = (x - region_grid_origin_.x()) / region_cell_m, gy = (y - region_grid_origin_.y()) / region_cell_m;
  // Outside the grid no region can contain the point (the grid spans every region's bounds).
  if (!(gx >= 0.0f && gy >= 0.0f && gx < static_cast<float>(region_grid_cols_) && gy < static_cast<float>(region_grid_rows_)))
    return -1;
  const std::size_t index = static_cast<std::size_t>(static_cast<int>(gy) * region_grid_cols_ + static_cast<int>(gx));
  const std::vector<int>& candidates = region_cells_[index];
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto r = static_cast<std::size_t>(candidates[k]);
    if (k + 1 == candidates.size() && region_cell_covered_[index])
      return candidates[k];
    const Eigen::Vector4f& b = region_bounds_[r];
    if (x >= b[0] && y >= b[1] && x <= b[2] && y <= b[3] && pointInPolygon(regions[r].polygon, x, y))
      return candidates[k];
  }
  return -1;
}

float
World::patchReflectance(int region) const
{
  if (region < 0)
    return materials[static_cast<std::size_t>(default_class)].reflectance_mean;
  return patch_reflectance_[static_cast<std::size_t>(region)];
}

float
World::reliefHeight(int class_index, float x, float y) const
{
  const Material& m = materials[static_cast<std::size_t>(class_index)];
  const float a = m.amplitude_m, s = m.scale_m;
  switch (m.relief) {
  case Relief::smooth:
    return a * (2.0f * hashUnit(lattice(x * 100.0f), lattice(y * 100.0f), 3u) - 1.0f);
  case Relief::tiles: {
    const float u = x / s - std::floor(x / s), v = y / s - std::floor(y / s);
    const float joint = 0.01f / s;
    return (u < joint || v < joint) ? -a : 0.0f;
  }
  case Relief::cobblestones: {
    const float row = std::floor(y / s);
    const float shifted = x / s + 0.5f * (static_cast<int>(row) & 1);
    const float u = shifted - std::floor(shifted), v = y / s - row;
    const float d = 2.0f * std::max(std::abs(u - 0.5f), std::abs(v - 0.5f));
    constexpr float stone = 0.8f; // the stone's share of its cell; the rest is joint
    if (d > stone)
      return -0.5f * a;
    const float r = d / stone;
    const float tilt = 0.6f + 0.4f * hashUnit(lattice(shifted), lattice(row), 5u);
    return a * (1.0f - r * r) * tilt - 0.5f * a * (1.0f - tilt);
  }
  case Relief::gravel:
    return a * (valueNoise(x / s, y / s, 7u) + 0.5f * valueNoise(3.0f * x / s, 3.0f * y / s, 8u) - 0.75f);
  case Relief::grass:
    return 0.0f;
  }
  return 0.0f;
}

int
World::elevationAt(float x, float y) const
{
  for (std::size_t e = elevations.size(); e-- > 0;) {
    const Eigen::Vector4f& b = elevation_bounds_[e];
    if (x >= b[0] && y >= b[1] && x <= b[2] && y <= b[3] && pointInPolygon(elevations[e].polygon, x, y))
      return static_cast<int>(e);
  }
  return -1;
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
    const Eigen::Vector4f& b = elevation_bounds_[e];
    if (b[0] > seg_hi.x() || b[1] > seg_hi.y() || b[2] < seg_lo.x() || b[3] < seg_lo.y())
      continue;
    const std::vector<Eigen::Vector2f>& polygon = elevations[e].polygon;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2f a = polygon[i], edge = polygon[(i + 1) % polygon.size()] - a;
      const float denominator = cross2(d, edge);
      if (std::abs(denominator) < 1e-12f)
        continue;
      const float t = cross2(a - o, edge) / denominator;
      const float u = cross2(a - o, d) / denominator;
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

std::vector<Material>
World::defaultMaterials()
{
  // Reflectances: grass high (chlorophyll), asphalt low (§4.2), cobblestones and gravel between
  // with overlapping spreads; tuned against the real cells of docs/simulation.md.
  std::vector<Material> m(5);
  m[0] = {"asphalt", 0.20f, 0.05f, 0.02f, 0.7f, -0.02f, 0.0f, Relief::smooth, 0.002f, 0.01f, 0.0f, 1.0f,
          {{90, 90, 92}}, 0.10f};
  m[1] = {"cobblestones", 0.23f, 0.07f, 0.025f, 0.7f, -0.02f, 0.0f, Relief::cobblestones, 0.015f, 0.12f, 0.0f, 3.0f,
          {{105, 112, 128}}, 0.22f};
  m[2] = {"grass", 0.27f, 0.09f, 0.04f, 0.5f, -0.03f, 0.0f, Relief::grass, 0.045f, 0.02f, 15.0f, 1.8f,
          {{70, 120, 50}}, 0.25f};
  m[3] = {"gravel", 0.24f, 0.08f, 0.025f, 0.7f, -0.02f, 0.0f, Relief::gravel, 0.018f, 0.04f, 0.0f, 2.5f,
          {{160, 145, 110}}, 0.28f};
  m[4] = {"tiles", 0.25f, 0.06f, 0.03f, 0.8f, -0.02f, 0.04f, Relief::tiles, 0.004f, 0.3f, 0.0f, 1.3f,
          {{165, 110, 95}}, 0.12f};
  return m;
}

World
World::flat(int class_index)
{
  World world;
  world.materials = defaultMaterials();
  world.default_class = class_index;
  world.regions.push_back({class_index, {{-20.0f, -20.0f}, {20.0f, -20.0f}, {20.0f, 20.0f}, {-20.0f, 20.0f}}});
  world.finalize();
  return world;
}

} // namespace pcl_terrain::simulation
