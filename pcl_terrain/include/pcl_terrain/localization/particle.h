// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace pcl_terrain {

/** \brief A planar pose (x, y, θ) in the map frame: metres, metres, radians. */
using Pose2d = Eigen::Vector3d;

/** \brief One hypothesis of the robot's pose with its importance weight (§2.5, Alg. 3).
 * \ingroup localization
 */
struct Particle {
  double x{0.0};      ///< map frame, metres
  double y{0.0};      ///< map frame, metres
  double theta{0.0};  ///< heading, radians in [−π, π]
  double weight{0.0}; ///< normalized over the particle set

  /** \brief The pose (x, y, θ). */
  Pose2d
  pose() const
  {
    return Pose2d(x, y, theta);
  }
};

/** \brief A set of particles. */
using Particles = std::vector<Particle>;

/** \brief The angle in [−π, π] equal to `angle` modulo 2π. */
inline double
normalizeAngle(double angle)
{
  // Most angles are already in range, and std::remainder is a libm call.
  if (angle >= -M_PI && angle <= M_PI)
    return angle;
  return std::remainder(angle, 2.0 * M_PI);
}

} // namespace pcl_terrain
