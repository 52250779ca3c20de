// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/localization/odometry_motion_model.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::OdometryMotionModel;
using pcl_terrain::OdometryMotionModelParameters;
using pcl_terrain::Particle;
using pcl_terrain::Particles;
using pcl_terrain::Pose2d;
using pcl_terrain_test::errorMessage;

constexpr int samples = 200000;

struct Moments {
  Eigen::Vector3d mean;
  Eigen::Vector3d variance;
};

Moments
moments(const Particles& particles)
{
  Moments m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (const Particle& p : particles)
    m.mean += p.pose();
  m.mean /= particles.size();
  for (const Particle& p : particles)
    m.variance += (p.pose() - m.mean).cwiseAbs2();
  m.variance /= particles.size() - 1.0;
  return m;
}

OdometryMotionModelParameters
noise(double a1, double a2, double a3, double a4)
{
  OdometryMotionModelParameters parameters;
  parameters.alpha1 = a1;
  parameters.alpha2 = a2;
  parameters.alpha3 = a3;
  parameters.alpha4 = a4;
  return parameters;
}

TEST(OdometryMotionModel, StraightStepMomentsMatchTheNoise)
{
  // δ_rot1 = δ_rot2 = 0, δ_trans = d: r1, r2 ~ N(0, α2 d²), t ~ N(d, α3 d²), independent.
  // E[x] = d E[cos r1] = d e^{−σ²/2}; Var y = E[t²] E[sin² r1] = d²(1 + α3)(1 − e^{−2σ²})/2;
  // Var θ = 2 α2 d²; Var x = E[t²] E[cos² r1] − E[x]² with E[cos² r1] = (1 + e^{−2σ²})/2.
  const double d = 0.5, a2 = 0.1, a3 = 0.2;
  const OdometryMotionModel model(noise(0.3, a2, a3, 0.4));
  Particles particles(samples);
  std::mt19937 rng{42};
  model.apply(particles, Pose2d(1.0, 2.0, 0.0), Pose2d(1.0 + d, 2.0, 0.0), rng);
  const Moments m = moments(particles);
  const double s2 = a2 * d * d, t2 = d * d * (1.0 + a3);
  const double mean_x = d * std::exp(-s2 / 2.0);
  EXPECT_NEAR(m.mean.x(), mean_x, 3e-3);
  EXPECT_NEAR(m.mean.y(), 0.0, 3e-3);
  EXPECT_NEAR(m.mean.z(), 0.0, 3e-3);
  // 2 % is about six standard errors of a variance from 200 000 samples.
  const double var_x = t2 * (1.0 + std::exp(-2.0 * s2)) / 2.0 - mean_x * mean_x;
  const double var_y = t2 * (1.0 - std::exp(-2.0 * s2)) / 2.0;
  EXPECT_NEAR(m.variance.x(), var_x, 0.02 * var_x);
  EXPECT_NEAR(m.variance.y(), var_y, 0.02 * var_y);
  EXPECT_NEAR(m.variance.z(), 2.0 * a2 * d * d, 0.02 * 2.0 * a2 * d * d);
}

TEST(OdometryMotionModel, TurnOnTheSpotMomentsMatchTheNoise)
{
  // δ_trans = 0 → δ_rot1 = 0, δ_rot2 = φ: Var θ = α1 φ², and the translation noise α4 φ² moves
  // the particle along its heading θ = 0: x ~ N(0, α4 φ²), y = 0.
  const double phi = 0.8, a1 = 0.2, a4 = 0.05;
  const OdometryMotionModel model(noise(a1, 0.3, 0.4, a4));
  Particles particles(samples);
  std::mt19937 rng{7};
  model.apply(particles, Pose2d(0.0, 0.0, 0.0), Pose2d(0.0, 0.0, phi), rng);
  const Moments m = moments(particles);
  EXPECT_NEAR(m.mean.z(), phi, 3e-3);
  EXPECT_NEAR(m.variance.z(), a1 * phi * phi, 0.02 * a1 * phi * phi);
  EXPECT_NEAR(m.mean.x(), 0.0, 2e-3);
  EXPECT_NEAR(m.variance.x(), a4 * phi * phi, 0.02 * a4 * phi * phi);
  EXPECT_NEAR(m.variance.y(), 0.0, 1e-12);
}

TEST(OdometryMotionModel, StepIsTakenInEachParticlesOwnFrame)
{
  // Odometry heading π/2 driving +y by 1 m = "1 m forward"; a particle heading 0 moves +x.
  const OdometryMotionModel model(noise(0.0, 0.0, 0.0, 0.0));
  Particles particles(2);
  particles[1].theta = M_PI;
  std::mt19937 rng{1};
  model.apply(particles, Pose2d(5.0, 5.0, M_PI / 2.0), Pose2d(5.0, 6.0, M_PI / 2.0 + 0.1), rng);
  EXPECT_NEAR(particles[0].x, 1.0, 1e-12);
  EXPECT_NEAR(particles[0].y, 0.0, 1e-12);
  EXPECT_NEAR(particles[0].theta, 0.1, 1e-12);
  EXPECT_NEAR(particles[1].x, -1.0, 1e-12);
  EXPECT_NEAR(particles[1].y, 0.0, 1e-12);
  EXPECT_NEAR(particles[1].theta, -M_PI + 0.1, 1e-12);
}

TEST(OdometryMotionModel, JumpIsRefusedAndLeavesTheParticles)
{
  const OdometryMotionModel model;
  Particles particles(3);
  std::mt19937 rng{1};
  const std::string message =
      errorMessage<InvalidInput>([&] { model.apply(particles, Pose2d(0, 0, 0), Pose2d(3.0, 4.0, 0.0), rng); });
  EXPECT_NE(message.find("odometry step of 5 m"), std::string::npos) << message;
  EXPECT_NE(message.find("expected at most max_translation_m = 1 m"), std::string::npos) << message;
  const std::string turn =
      errorMessage<InvalidInput>([&] { model.apply(particles, Pose2d(0, 0, 0), Pose2d(0.0, 0.0, 2.0), rng); });
  EXPECT_NE(turn.find("max_rotation_rad"), std::string::npos) << turn;
  for (const Particle& p : particles)
    EXPECT_EQ(p.pose(), Pose2d::Zero());
}

TEST(OdometryMotionModel, NanOdometryIsRefused)
{
  const OdometryMotionModel model;
  Particles particles(3);
  std::mt19937 rng{1};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string message =
      errorMessage<InvalidInput>([&] { model.apply(particles, Pose2d(0, 0, 0), Pose2d(nan, 0.0, 0.0), rng); });
  EXPECT_NE(message.find("is not finite"), std::string::npos) << message;
}

TEST(OdometryMotionModelParameters, InvalidFieldsAreNamed)
{
  OdometryMotionModelParameters parameters;
  parameters.alpha3 = -0.1;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { OdometryMotionModel{parameters}; }),
            "[pcl_terrain::OdometryMotionModelParameters] alpha3 = -0.1; expected >= 0");
  parameters = OdometryMotionModelParameters();
  parameters.max_translation_m = 0.0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { OdometryMotionModel{parameters}; }),
            "[pcl_terrain::OdometryMotionModelParameters] max_translation_m = 0; expected > 0");
}

} // namespace
