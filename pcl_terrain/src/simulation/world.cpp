// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/simulation/noise.h>
#include <pcl_terrain/simulation/world.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::simulation {

std::vector<std::string>
World::classNames() const
{
  std::vector<std::string> names;
  for (const Material& material : materials)
    names.push_back(material.name);
  names.emplace_back(obstacle_class_name);
  return names;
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
    Eigen::AlignedBox2f extent;
    for (const Eigen::AlignedBox2f& b : region_bounds_)
      extent.extend(b);
    for (const Eigen::Vector2f& w : waypoints)
      extent.extend(w);
    Eigen::Vector2f lo = extent.min(), hi = extent.max();
    if (!(hi.x() > lo.x() && hi.y() > lo.y())) {
      lo = Eigen::Vector2f(-10.0f, -10.0f);
      hi = Eigen::Vector2f(10.0f, 10.0f);
    }
    map_min = lo - Eigen::Vector2f::Constant(2.0f);
    map_max = hi + Eigen::Vector2f::Constant(2.0f);
  }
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
    return a * (2.0f * hashUnit(latticeIndex(x * 100.0f), latticeIndex(y * 100.0f), 3u) - 1.0f);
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
    const float tilt = 0.6f + 0.4f * hashUnit(latticeIndex(shifted), latticeIndex(row), 5u);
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
    if (elevation_bounds_[e].contains(Eigen::Vector2f(x, y)) && pointInPolygon(elevations[e].polygon, x, y))
      return static_cast<int>(e);
  }
  return -1;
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
