// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/simulation/lidar_simulator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace pcl_terrain::simulation {

namespace {
constexpr float radians_per_degree = 3.14159265358979f / 180.0f;
}

LidarModel
LidarModel::angularGrid(int rows, int columns, float horizontal_fov_deg, float vertical_fov_deg)
{
  LidarModel model;
  model.rows = rows;
  model.columns = columns;
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      const float u = columns > 1 ? static_cast<float>(col) / static_cast<float>(columns - 1) : 0.5f;
      const float v = rows > 1 ? static_cast<float>(row) / static_cast<float>(rows - 1) : 0.5f;
      const float azimuth = (0.5f - u) * horizontal_fov_deg * radians_per_degree;
      const float elevation = (0.5f - v) * vertical_fov_deg * radians_per_degree;
      model.directions.emplace_back(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                    std::sin(elevation));
    }
  return model;
}

void
LidarModel::validate() const
{
  constexpr const char* where = "pcl_terrain::simulation::LidarModel";
  check::atLeast(where, "rows", rows, 1);
  check::atLeast(where, "columns", columns, 1);
  for (std::size_t p = 0; p < patternCount(); ++p) {
    const std::vector<Eigen::Vector3f>& list = pattern(p);
    const std::string name = p == 0 ? std::string("directions") : "extra_patterns[" + std::to_string(p - 1) + "]";
    if (list.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns))
      PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] " << name << " = " << list.size()
                                              << "; expected rows x columns = " << rows * columns);
    for (const Eigen::Vector3f& d : list)
      if (!(std::abs(d.norm() - 1.0f) < 1e-3f))
        PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] a direction of " << name << " has norm " << d.norm()
                                                << "; expected unit vectors");
  }
  check::greater(where, "min_range_m", min_range_m, 0.0f);
  check::greater(where, "max_range_m", max_range_m, min_range_m);
  check::atLeast(where, "range_noise_m", range_noise_m, 0.0f);
  check::atLeast(where, "range_quantum_m", range_quantum_m, 0.0f);
  check::atLeast(where, "intensity_noise", intensity_noise, 0.0f);
  check::inRange(where, "intensity_bits", intensity_bits, 1, 24);
  check::inRange(where, "detection_threshold", detection_threshold, 0.0f, 1.0f);
  check::inRange(where, "dropout_fraction", dropout_fraction, 0.0f, 1.0f);
  check::inRange(where, "outlier_fraction", outlier_fraction, 0.0f, 1.0f);
}

LidarSimulator::LidarSimulator(const World& world, LidarModel model) : world_(world), model_(std::move(model))
{
  model_.validate();
}

LidarScan
LidarSimulator::scan(const Eigen::Isometry3f& world_T_lidar, std::uint32_t seed, std::size_t pattern) const
{
  const LidarModel& m = model_;
  if (pattern >= m.patternCount())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::simulation::LidarSimulator::scan] pattern = "
                                            << pattern << "; expected < " << m.patternCount());
  const std::vector<Eigen::Vector3f>& directions = m.pattern(pattern);
  LidarScan scan;
  scan.cloud.resize(static_cast<std::uint32_t>(m.columns), static_cast<std::uint32_t>(m.rows));
  scan.cloud.is_dense = false;
  const std::size_t n = scan.cloud.size();
  scan.labels.assign(n, no_class);
  scan.objects.assign(n, no_class);
  scan.instances.assign(n, -1);
  scan.kinds.assign(n, ReturnKind::no_return);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const Eigen::Matrix3f world_R_lidar = world_T_lidar.linear();
  const Eigen::Vector3f origin = world_T_lidar.translation();
  const float levels = std::ldexp(1.0f, m.intensity_bits);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  for (std::size_t i = 0; i < n; ++i) {
    const float n_range = normal(rng), n_reflect = normal(rng), n_intensity = normal(rng);
    const float u_drop = uniform(rng), u_outlier = uniform(rng), u_outlier_range = uniform(rng);
    const float u_shiny = uniform(rng), u_grass = uniform(rng);

    pcl::PointXYZI& point = scan.cloud[i];
    point.x = point.y = point.z = nan;
    point.intensity = 0.0f;
    const Eigen::Vector3f& d_lidar = directions[i];
    const Eigen::Vector3f ray = world_R_lidar * d_lidar;
    const WorldHit hit = world_.castRay(origin, ray, m.max_range_m * 1.05f);
    if (!(hit.range <= m.max_range_m) || hit.range < m.min_range_m)
      continue; // no return: nothing within range, as for the sky

    float range = hit.range;
    float cos_incidence = 0.0f;
    float intensity = 0.0f;
    float shiny_fraction = 0.0f;
    if (hit.obstacle >= 0) {
      const Obstacle& ob = world_.obstacles[static_cast<std::size_t>(hit.obstacle)];
      cos_incidence = std::max(0.0f, -ray.dot(hit.normal));
      intensity = (ob.reflectance + ob.reflectance_sigma * n_reflect) * cos_incidence;
      if (ob.object_class == "car")
        shiny_fraction = 0.3f; // lacquer and glass mirror the beam away near normal incidence
    }
    else {
      const Material& mat = world_.materials[static_cast<std::size_t>(hit.label)];
      // Grazing angle against the ground plane (tilted on a slope).
      const float sin_grazing = std::max(-ray.dot(hit.normal), 0.05f);
      if (hit.normal.z() < 0.5f) {
        // A kerb's face: the class's reflectance without its relief.
        cos_incidence = std::max(0.0f, -ray.dot(hit.normal));
      }
      else if (mat.relief == Relief::grass) {
        // The blade layer stops the beam after an exponential free path; the path through the
        // layer grows as the beam gets flatter, so grass looks rougher far away.
        const float layer_path = mat.amplitude_m / sin_grazing;
        const float free_path = mat.density > 0.0f ? -std::log(1.0f - 0.999f * u_grass) / mat.density
                                                   : std::numeric_limits<float>::infinity();
        if (free_path < layer_path)
          range = hit.range - layer_path + free_path;
        // Blades face every way: the incidence law is flattened by the material's exponent.
        cos_incidence = sin_grazing;
      }
      else {
        const Eigen::Vector3f p = hit.point;
        float h = world_.reliefHeight(hit.label, p.x(), p.y());
        Eigen::Vector3f q = origin + (hit.range - h / sin_grazing) * ray;
        h = world_.reliefHeight(hit.label, q.x(), q.y());
        range = hit.range - h / sin_grazing;
        q = origin + range * ray;
        constexpr float step = 0.01f;
        const float dx = world_.reliefHeight(hit.label, q.x() + step, q.y()) - world_.reliefHeight(hit.label, q.x() - step, q.y());
        const float dy = world_.reliefHeight(hit.label, q.x(), q.y() + step) - world_.reliefHeight(hit.label, q.x(), q.y() - step);
        const Eigen::Vector3f surface_normal = (hit.normal + Eigen::Vector3f(-dx / (2.0f * step), -dy / (2.0f * step), 0.0f)).normalized();
        cos_incidence = std::max(0.0f, -ray.dot(surface_normal));
      }
      const float rho = world_.patchReflectance(hit.region) + mat.reflectance_sigma * n_reflect;
      intensity = rho * std::pow(std::max(cos_incidence, 1e-3f), mat.incidence_exponent) *
                  std::max(0.1f, 1.0f + mat.range_gain * (range - 2.0f));
      shiny_fraction = mat.shiny_fraction;
    }
    intensity += m.intensity_noise * n_intensity;

    ReturnKind kind = ReturnKind::valid;
    if (u_drop < m.dropout_fraction)
      kind = ReturnKind::dropout;
    else if (shiny_fraction > 0.0f && u_shiny < shiny_fraction * std::pow(cos_incidence, 8.0f))
      kind = ReturnKind::too_shiny;
    else if (intensity < m.detection_threshold)
      kind = ReturnKind::too_weak;
    else if (u_outlier < m.outlier_fraction)
      kind = ReturnKind::outlier;
    scan.kinds[i] = kind;
    if (kind != ReturnKind::valid && kind != ReturnKind::outlier)
      continue;

    if (kind == ReturnKind::outlier)
      range = m.min_range_m + u_outlier_range * (m.max_range_m - m.min_range_m);
    else
      range += m.range_noise_m * n_range;
    if (m.range_quantum_m > 0.0f)
      range = std::round(range / m.range_quantum_m) * m.range_quantum_m;
    range = std::clamp(range, m.min_range_m, m.max_range_m);
    point.getVector3fMap() = range * d_lidar;
    point.intensity = std::clamp(std::floor(intensity * levels), 1.0f, levels - 1.0f) / levels;
    scan.labels[i] = kind == ReturnKind::valid ? hit.label : no_class;
    scan.objects[i] = kind == ReturnKind::valid ? hit.object_class : no_class;
    scan.instances[i] = kind == ReturnKind::valid && hit.obstacle >= 0 ? world_.instanceOf(hit.obstacle) : -1;
  }
  return scan;
}

} // namespace pcl_terrain::simulation
