// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pcl_terrain::simulation {

namespace {

constexpr float deg = 3.14159265358979f / 180.0f;

/** Ray–box intersection (slab method): distance along the unit ray, or infinity. */
float
intersectBox(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, const BoxObstacle& box)
{
  float near = 0.0f;
  float far = std::numeric_limits<float>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-9f) {
      if (origin[axis] < box.min_corner[axis] || origin[axis] > box.max_corner[axis])
        return std::numeric_limits<float>::infinity();
      continue;
    }
    float t0 = (box.min_corner[axis] - origin[axis]) / direction[axis];
    float t1 = (box.max_corner[axis] - origin[axis]) / direction[axis];
    if (t0 > t1)
      std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far)
      return std::numeric_limits<float>::infinity();
  }
  return near;
}

int
classAt(const SyntheticScene& scene, float x, float y)
{
  for (const auto& patch : scene.patches)
    if (x >= patch.x_min && x < patch.x_max && y >= patch.y_min && y < patch.y_max)
      return patch.class_index;
  return scene.background_class;
}

} // namespace

SyntheticScene
SyntheticScene::campusPatch()
{
  SyntheticScene scene;
  scene.class_names = {"asphalt", "cobblestones", "grass", "gravel", "tiles"};
  // Grass reflects near-infrared strongly (chlorophyll), asphalt weakly (§4.2); the others lie in
  // between with overlapping spreads.
  scene.class_reflectance = {{0.18f, 0.04f, 0.003f},
                             {0.30f, 0.07f, 0.015f},
                             {0.62f, 0.08f, 0.025f},
                             {0.38f, 0.07f, 0.012f},
                             {0.45f, 0.05f, 0.002f}};
  scene.patches = {{0.0f, 1.2f, -8.0f, 8.0f, 0},   {1.2f, 1.9f, -8.0f, 0.0f, 1},
                   {1.2f, 1.9f, 0.0f, 8.0f, 2},    {1.9f, 2.8f, -8.0f, 8.0f, 3},
                   {2.8f, 16.0f, -8.0f, 8.0f, 4}};
  scene.boxes = {{{2.2f, 0.6f, 0.0f}, {2.6f, 1.4f, 0.45f}}, // a bench
                 {{3.6f, -2.5f, 0.0f}, {3.8f, -0.5f, 1.2f}}}; // a wall segment
  return scene;
}

RayHit
castRay(const SyntheticScene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction)
{
  RayHit hit{std::numeric_limits<float>::infinity(), no_class, {}};
  for (const auto& box : scene.boxes) {
    const float t = intersectBox(origin, direction, box);
    if (t < hit.range)
      hit = {t, static_cast<int>(scene.class_names.size()), scene.obstacle_reflectance};
  }
  if (direction.z() < 0.0f) {
    const float t = -origin.z() / direction.z();
    if (t < hit.range) {
      const Eigen::Vector3f point = origin + t * direction;
      const int label = classAt(scene, point.x(), point.y());
      hit = {t, label, scene.class_reflectance[static_cast<std::size_t>(label)]};
    }
  }
  return hit;
}

SyntheticFrame
scanScene(const SyntheticScene& scene, const AngularScanOptions& options)
{
  constexpr const char* where = "pcl_terrain::simulation::scanScene";
  check::atLeast(where, "columns", options.columns, 1);
  check::atLeast(where, "rows", options.rows, 1);
  check::greater(where, "max_range_m", options.max_range_m, options.min_range_m);
  check::inRange(where, "invalid_fraction", options.invalid_fraction, 0.0f, 1.0f);
  check::inRange(where, "outlier_fraction", options.outlier_fraction, 0.0f, 1.0f);
  if (scene.class_reflectance.size() != scene.class_names.size())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << scene.class_names.size()
                                            << " classes but " << scene.class_reflectance.size()
                                            << " reflectances");

  const auto& m = options.mounting;
  SyntheticFrame frame;
  frame.ground_T_sensor = GroundPlane::fromMounting(m.height_m, m.pitch_rad, m.roll_rad).groundFromSensor();
  const Eigen::Matrix3f ground_R_sensor = frame.ground_T_sensor.linear();
  const Eigen::Vector3f origin = frame.ground_T_sensor.translation();

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::normal_distribution<float> normal(0.0f, 1.0f);

  frame.cloud.resize(static_cast<std::uint32_t>(options.columns), static_cast<std::uint32_t>(options.rows));
  frame.labels.assign(frame.cloud.size(), no_class);
  frame.cloud.is_dense = false;
  for (int row = 0; row < options.rows; ++row)
    for (int col = 0; col < options.columns; ++col) {
      const float u = options.columns > 1 ? static_cast<float>(col) / (options.columns - 1) : 0.5f;
      const float v = options.rows > 1 ? static_cast<float>(row) / (options.rows - 1) : 0.5f;
      // Column 0 looks left, row 0 looks up, as an image seen from behind the sensor.
      const float azimuth = (0.5f - u) * options.horizontal_fov_deg * deg;
      const float elevation = (0.5f - v) * options.vertical_fov_deg * deg;
      const Eigen::Vector3f ray_sensor(std::cos(elevation) * std::cos(azimuth),
                                       std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      const Eigen::Vector3f ray = ground_R_sensor * ray_sensor;

      const RayHit hit = castRay(scene, origin, ray);
      const float range = hit.range;
      int label = hit.label;
      const Reflectance& reflectance = hit.reflectance;

      pcl::PointXYZI& point = frame.cloud.at(col, row);
      const int index = row * options.columns + col;
      const float nan = std::numeric_limits<float>::quiet_NaN();
      // Draw every random number for every pixel so that one pixel's fate does not shift the
      // others' noise (a scene edit changes only the pixels it touches).
      const float noise_range = normal(rng) * options.range_noise_m;
      const float noise_intensity = normal(rng);
      const float noise_surface = normal(rng);
      const float draw_invalid = uniform(rng);
      const float draw_outlier = uniform(rng);
      const float outlier_range = options.min_range_m + uniform(rng) * (options.max_range_m - options.min_range_m);
      if (!(range >= options.min_range_m && range <= options.max_range_m)) {
        point.x = point.y = point.z = nan;
        point.intensity = 0.0f;
        continue;
      }
      // Along the beam, a rough surface looks like a range change of roughness / sin(incidence).
      const float incidence = std::asin(std::min(1.0f, std::abs(ray.z())));
      const float measured = range + noise_range +
                             noise_surface * reflectance.roughness_m / std::max(std::sin(incidence), 0.2f);
      float intensity = (reflectance.mean + reflectance.sigma * noise_intensity) *
                        (0.6f + 0.4f * std::sin(incidence));
      intensity = std::clamp(intensity, 1.0f / 4096.0f, 1.0f);
      float used_range = measured;
      if (draw_invalid < options.invalid_fraction) {
        intensity = 0.0f;
        label = no_class;
      }
      else if (draw_outlier < options.outlier_fraction) {
        used_range = outlier_range;
        label = no_class;
      }
      point.getVector3fMap() = used_range * ray_sensor;
      point.intensity = intensity;
      frame.labels[index] = label;
    }
  return frame;
}

} // namespace pcl_terrain::simulation
