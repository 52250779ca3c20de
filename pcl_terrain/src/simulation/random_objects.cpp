// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/simulation/random_objects.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::simulation {

namespace {

// Every draw is a statement of its own, never two in one call: a call's arguments are evaluated in
// an unspecified order (gcc right to left, clang left to right), and one seed must place the same
// objects whatever the compiler. The order is the one gcc gave the former nested calls, so that
// existing drives keep their objects.
float
uniform(std::mt19937& rng, float low, float high)
{
  return std::uniform_real_distribution<float>(low, high)(rng);
}

Obstacle
part(const std::string& object_class, Shape shape, const Eigen::Vector2f& size, float z_min, float z_max,
     float reflectance, float sigma, const Rgb& colour)
{
  Obstacle ob;
  ob.object_class = object_class;
  ob.shape = shape;
  ob.size = size;
  ob.z_min_m = z_min;
  ob.z_max_m = z_max;
  ob.reflectance = reflectance;
  ob.reflectance_sigma = sigma;
  ob.colour = colour;
  return ob;
}

// The radius of the circle around an obstacle's footprint.
float
footprintRadius(const Obstacle& ob)
{
  return ob.shape == Shape::cylinder ? ob.size.x() : 0.5f * ob.size.norm();
}

float
distanceToSegment(const Eigen::Vector2f& p, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
  const Eigen::Vector2f ab = b - a;
  const float t = ab.squaredNorm() > 0.0f ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f) : 0.0f;
  return (a + t * ab - p).norm();
}

float
distanceToRoute(const World& world, const Eigen::Vector2f& p)
{
  const auto& w = world.waypoints;
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    best = std::min(best, distanceToSegment(p, w[i], w[i + 1]));
  if (world.closed_loop && w.size() > 2)
    best = std::min(best, distanceToSegment(p, w.back(), w.front()));
  return best;
}

} // namespace

const std::vector<std::string>&
randomObjectClasses()
{
  static const std::vector<std::string> classes{"bench", "birch", "boxwood", "car", "roses", "stone"};
  return classes;
}

std::vector<Obstacle>
drawObject(const std::string& object_class, const Eigen::Vector2f& centre, float yaw_rad, std::mt19937& rng)
{
  std::vector<Obstacle> parts;
  // Offsets of parts in the object's own frame (x along its length).
  std::vector<Eigen::Vector2f> offsets;
  if (object_class == "bench") {
    const float length = uniform(rng, 1.4f, 2.0f), width = uniform(rng, 0.40f, 0.55f);
    const float seat = uniform(rng, 0.38f, 0.48f), rho = uniform(rng, 0.25f, 0.40f);
    const Rgb wood{{120, 80, 50}};
    parts.push_back(part("bench", Shape::box, {length, width}, seat - 0.05f, seat, rho, 0.05f, wood));
    offsets.emplace_back(0.0f, 0.0f);
    for (const float side : {-1.0f, 1.0f}) {
      parts.push_back(part("bench", Shape::box, {0.06f, width * 0.9f}, 0.0f, seat - 0.05f, rho, 0.05f, {{60, 60, 60}}));
      offsets.emplace_back(side * (0.5f * length - 0.15f), 0.0f);
    }
    parts.push_back(part("bench", Shape::box, {length, 0.05f}, seat + 0.05f, seat + uniform(rng, 0.35f, 0.45f), rho,
                         0.05f, wood));
    offsets.emplace_back(0.0f, -0.5f * width);
  }
  else if (object_class == "birch") {
    const float height = uniform(rng, 6.0f, 12.0f);
    const float trunk_rho = uniform(rng, 0.55f, 0.70f), trunk_radius = uniform(rng, 0.08f, 0.20f);
    parts.push_back(part("birch", Shape::cylinder, {trunk_radius, 0.0f}, 0.0f, height, trunk_rho, 0.06f,
                         {{225, 225, 215}}));
    const float crown_rho = uniform(rng, 0.45f, 0.55f), crown_base = uniform(rng, 2.5f, 4.0f);
    const float crown_radius = uniform(rng, 1.5f, 2.5f);
    parts.push_back(part("birch", Shape::cylinder, {crown_radius, 0.0f}, crown_base, height, crown_rho, 0.10f,
                         {{80, 130, 50}}));
    offsets.assign(2, Eigen::Vector2f::Zero());
  }
  else if (object_class == "boxwood") {
    const float height = uniform(rng, 0.4f, 1.0f), rho = uniform(rng, 0.45f, 0.55f);
    const bool hedge = uniform(rng, 0.0f, 1.0f) < 0.5f;
    Eigen::Vector2f size;
    if (hedge) {
      size.y() = uniform(rng, 0.4f, 0.8f);
      size.x() = uniform(rng, 0.5f, 1.8f);
    }
    else
      size = {uniform(rng, 0.3f, 0.6f), 0.0f};
    parts.push_back(part("boxwood", hedge ? Shape::box : Shape::cylinder, size, 0.0f, height, rho, 0.07f,
                         {{40, 90, 35}}));
    offsets.emplace_back(0.0f, 0.0f);
  }
  else if (object_class == "car") {
    const float length = uniform(rng, 3.8f, 4.8f), width = uniform(rng, 1.65f, 1.90f);
    const float floor = uniform(rng, 0.15f, 0.20f), waist = uniform(rng, 0.8f, 0.9f), rho = uniform(rng, 0.15f, 0.45f);
    const Rgb paint{{static_cast<std::uint8_t>(uniform(rng, 20.0f, 220.0f)), 60, 140}};
    parts.push_back(part("car", Shape::box, {length, width}, floor, waist, rho, 0.04f, paint));
    parts.push_back(part("car", Shape::box, {0.55f * length, width - 0.1f}, waist, uniform(rng, 1.4f, 1.6f), rho, 0.04f,
                         {{50, 60, 70}}));
    offsets.emplace_back(0.0f, 0.0f);
    offsets.emplace_back(-0.08f * length, 0.0f);
  }
  else if (object_class == "roses") {
    const float rho = uniform(rng, 0.30f, 0.42f), height = uniform(rng, 0.5f, 1.3f);
    const float radius = uniform(rng, 0.25f, 0.7f);
    parts.push_back(part("roses", Shape::cylinder, {radius, 0.0f}, 0.0f, height, rho, 0.12f, {{170, 40, 60}}));
    offsets.emplace_back(0.0f, 0.0f);
  }
  else if (object_class == "stone") {
    const float across = uniform(rng, 0.2f, 0.6f), rho = uniform(rng, 0.20f, 0.35f);
    const bool block = uniform(rng, 0.0f, 1.0f) < 0.5f;
    const float height = uniform(rng, 0.15f, 0.7f);
    const Eigen::Vector2f size =
        block ? Eigen::Vector2f(across, across * uniform(rng, 0.6f, 1.0f)) : Eigen::Vector2f(0.5f * across, 0.0f);
    parts.push_back(part("stone", block ? Shape::box : Shape::cylinder, size, 0.0f, height, rho, 0.03f,
                         {{130, 130, 125}}));
    offsets.emplace_back(0.0f, 0.0f);
  }
  else {
    std::string list;
    for (const auto& name : randomObjectClasses())
      list += (list.empty() ? "" : ", ") + name;
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::drawObject] object class '"
                                            << object_class << "'; expected one of " << list);
  }
  const Eigen::Rotation2Df world_R_object(yaw_rad);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    parts[i].centre = centre + world_R_object * offsets[i];
    parts[i].yaw_rad = yaw_rad;
    parts[i].part_of = i == 0 ? -1 : 0;
  }
  return parts;
}

void
placeRandomObjects(World& world, std::uint32_t seed)
{
  constexpr const char* where = "pcl_terrain::simulation::placeRandomObjects";
  // A stream of its own, so that the objects do not shift the other draws of the seed.
  std::seed_seq sequence{seed, 0x0B7EC75u};
  std::mt19937 rng(sequence);
  for (const RandomObjects& request : world.random_objects) {
    if (request.count_per_class < 0)
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] count_per_class = " << request.count_per_class
                                              << "; expected >= 0");
    if (!(request.area_max.x() > request.area_min.x() && request.area_max.y() > request.area_min.y()))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] area [" << request.area_min.transpose() << "] – ["
                                              << request.area_max.transpose() << "] is empty; expected max > min");
    const std::vector<std::string>& classes = request.classes.empty() ? randomObjectClasses() : request.classes;
    // Round-robin over the classes, so that a crowded area crowds all classes alike.
    for (int k = 0; k < request.count_per_class; ++k)
      for (const std::string& object_class : classes) {
        bool placed = false;
        for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
          const float y = uniform(rng, request.area_min.y(), request.area_max.y());
          const Eigen::Vector2f centre(uniform(rng, request.area_min.x(), request.area_max.x()), y);
          std::vector<Obstacle> parts = drawObject(object_class, centre, uniform(rng, 0.0f, static_cast<float>(EIGEN_PI)), rng);
          // The object's extent: its widest ground part (a birch's crown is not in the way).
          float radius = 0.0f;
          for (const Obstacle& p : parts)
            if (p.z_min_m < 0.5f)
              radius = std::max(radius, footprintRadius(p) + (p.centre - centre).norm());
          if (distanceToRoute(world, centre) < radius + request.route_clearance_m)
            continue;
          const bool free = std::none_of(world.obstacles.begin(), world.obstacles.end(), [&](const Obstacle& other) {
            return other.z_min_m < 0.5f &&
                   (other.centre - centre).norm() < radius + footprintRadius(other) + request.clearance_m;
          });
          if (!free)
            continue;
          const int first = static_cast<int>(world.obstacles.size());
          const float ground = world.groundHeight(centre.x(), centre.y());
          for (Obstacle& p : parts) {
            p.part_of = p.part_of >= 0 ? first + p.part_of : -1;
            p.z_min_m += ground;
            p.z_max_m += ground;
            world.obstacles.push_back(p);
          }
          placed = true;
        }
        if (!placed)
          PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] no free place for object " << k + 1 << " of class "
                                                  << object_class << " in the area [" << request.area_min.transpose()
                                                  << "] – [" << request.area_max.transpose()
                                                  << "] after 2000 draws; expected a larger area or fewer objects");
      }
  }
  world.random_objects.clear();
  world.finalize();
}

} // namespace pcl_terrain::simulation
