// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/localization/odometry_motion_model.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace {

/** Distance of a rotation from the nearest of 0 and π. */
double
rotationNoiseMagnitude(double rotation)
{
  return std::min(std::abs(normalizeAngle(rotation)), std::abs(normalizeAngle(rotation - M_PI)));
}

/** A zero-mean Gaussian sample of the given variance; 0 without variance, as the distribution
 * needs a positive σ. */
double
gaussian(std::mt19937& rng, std::normal_distribution<double>& standard, double variance)
{
  return variance > 0.0 ? std::sqrt(variance) * standard(rng) : 0.0;
}

} // namespace

void
OdometryMotionModelParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::OdometryMotionModelParameters";
  check::atLeast(where, prefix + "alpha1", alpha1, 0.0);
  check::atLeast(where, prefix + "alpha2", alpha2, 0.0);
  check::atLeast(where, prefix + "alpha3", alpha3, 0.0);
  check::atLeast(where, prefix + "alpha4", alpha4, 0.0);
  check::greater(where, prefix + "max_translation_m", max_translation_m, 0.0);
  check::inRange(where, prefix + "max_rotation_rad", max_rotation_rad, 1e-6, M_PI);
}

OdometryMotionModel::OdometryMotionModel(const OdometryMotionModelParameters& parameters) : parameters_(parameters)
{
  parameters_.validate();
}

void
OdometryMotionModel::apply(Particles& particles,
                           const Pose2d& odometry_previous,
                           const Pose2d& odometry_current,
                           std::mt19937& rng) const
{
  if (!odometry_previous.allFinite() || !odometry_current.allFinite())
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::OdometryMotionModel::apply] odometry ("
                                        << odometry_previous.transpose() << ") -> (" << odometry_current.transpose()
                                        << ") is not finite");
  const Eigen::Vector2d step = odometry_current.head<2>() - odometry_previous.head<2>();
  const double translation = step.norm();
  const double rotation = normalizeAngle(odometry_current.z() - odometry_previous.z());
  if (translation > parameters_.max_translation_m || std::abs(rotation) > parameters_.max_rotation_rad)
    PCL_TERRAIN_THROW(InvalidInput, "[pcl_terrain::OdometryMotionModel::apply] odometry step of "
                                        << translation << " m and " << rotation << " rad from ("
                                        << odometry_previous.transpose() << ") to (" << odometry_current.transpose()
                                        << "); expected at most max_translation_m = " << parameters_.max_translation_m
                                        << " m and max_rotation_rad = " << parameters_.max_rotation_rad << " rad");

  // amcl: a step of less than 1 cm has no direction of its own.
  const double rot1 = translation < 0.01 ? 0.0 : normalizeAngle(std::atan2(step.y(), step.x()) - odometry_previous.z());
  const double rot2 = normalizeAngle(rotation - rot1);
  const double r1 = rotationNoiseMagnitude(rot1), r2 = rotationNoiseMagnitude(rot2);
  const double t2 = translation * translation;
  const double rot1_variance = parameters_.alpha1 * r1 * r1 + parameters_.alpha2 * t2;
  const double translation_variance = parameters_.alpha3 * t2 + parameters_.alpha4 * (r1 * r1 + r2 * r2);
  const double rot2_variance = parameters_.alpha1 * r2 * r2 + parameters_.alpha2 * t2;

  std::normal_distribution<double> standard(0.0, 1.0);
  for (Particle& particle : particles) {
    const double rot1_hat = rot1 - gaussian(rng, standard, rot1_variance);
    const double translation_hat = translation - gaussian(rng, standard, translation_variance);
    const double rot2_hat = rot2 - gaussian(rng, standard, rot2_variance);
    particle.x += translation_hat * std::cos(particle.theta + rot1_hat);
    particle.y += translation_hat * std::sin(particle.theta + rot1_hat);
    particle.theta = normalizeAngle(particle.theta + rot1_hat + rot2_hat);
  }
}

} // namespace pcl_terrain
