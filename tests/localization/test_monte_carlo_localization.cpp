// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/localization/monte_carlo_localization.h>

#include "error_message.h"
#include "terrain_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::LocalizationObservation;
using pcl_terrain::LocalizationResult;
using pcl_terrain::MonteCarloLocalization;
using pcl_terrain::MonteCarloLocalizationParameters;
using pcl_terrain::normalizeAngle;
using pcl_terrain::Pose2d;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::ClassAt;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::worldClasses;

/** b expressed in a's frame, and its inverse. */
Pose2d
between(const Pose2d& a, const Pose2d& b)
{
  const double c = std::cos(a.z()), s = std::sin(a.z());
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  return Pose2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), normalizeAngle(b.z() - a.z()));
}
Pose2d
compose(const Pose2d& a, const Pose2d& step)
{
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return Pose2d(a.x() + c * step.x() - s * step.y(), a.y() + s * step.x() + c * step.y(), normalizeAngle(a.z() + step.z()));
}

/** Drives the robot through `truth` (one pose per frame): its odometry integrates each true
 * step 3 % too long and turning 0.002 rad per frame too far left, starting from `odometry_start`.
 * Returns the result of every frame; `jump_at` teleports nothing in the odometry (kidnapping is
 * a jump in `truth` the odometry does not see). */
std::vector<LocalizationResult>
drive(MonteCarloLocalization& mcl, const ClassAt& world, const std::vector<Pose2d>& truth, std::uint32_t seed = 3,
      int kidnap_at = -1)
{
  std::mt19937 rng{seed};
  std::vector<LocalizationResult> results;
  Pose2d odometry(100.0, -50.0, 1.0); // an odometry frame unrelated to the map's
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) {
      Pose2d step = between(truth[k - 1], truth[k]);
      if (static_cast<int>(k) == kidnap_at)
        step = Pose2d(0.1, 0.0, 0.0); // carried away: the wheels saw a normal step
      odometry = compose(odometry, Pose2d(1.03 * step.x(), 1.03 * step.y(), step.z() + 0.002));
    }
    results.push_back(mcl.update(odometry, pcl_terrain_test::observe(world, truth[k], rng)));
  }
  return results;
}

double
positionError(const LocalizationResult& result, const Pose2d& truth)
{
  return (result.pose.head<2>() - truth.head<2>()).norm();
}

/** Poses every 0.1 m on a circle of radius 10 m around (18, 18), counter-clockwise. */
std::vector<Pose2d>
circle(double start_m, double length_m)
{
  std::vector<Pose2d> poses;
  for (double s = start_m; s < start_m + length_m; s += 0.1) {
    const double a = s / 10.0;
    poses.emplace_back(18.0 + 10.0 * std::cos(a), 18.0 + 10.0 * std::sin(a), normalizeAngle(a + M_PI / 2.0));
  }
  return poses;
}

TEST(MonteCarloLocalization, ConvergesFromAGlobalStartOnAUniqueLayout)
{
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 5000;
  MonteCarloLocalization mcl(map, worldClasses(), parameters);
  mcl.initializeGlobally();
  double mean_x = 0.0, var_x = 0.0;
  for (const pcl_terrain::Particle& p : mcl.particles())
    mean_x += p.x / parameters.particles;
  for (const pcl_terrain::Particle& p : mcl.particles())
    var_x += (p.x - mean_x) * (p.x - mean_x) / parameters.particles;
  EXPECT_NEAR(std::sqrt(var_x), 36.0 / std::sqrt(12.0), 0.3); // uniform over the map
  const std::vector<Pose2d> truth = circle(0.0, 50.0);
  const std::vector<LocalizationResult> results = drive(mcl, world, truth);
  // The last 10 m: within 0.5 m and 0.1 rad throughout.
  for (std::size_t k = truth.size() - 100; k < truth.size(); ++k) {
    ASSERT_LT(positionError(results[k], truth[k]), 0.5) << "frame " << k;
    ASSERT_LT(std::abs(normalizeAngle(results[k].pose.z() - truth[k].z())), 0.1) << "frame " << k;
  }
  EXPECT_LT(results.back().spread(0, 0) + results.back().spread(1, 1), 0.5);
}

TEST(MonteCarloLocalization, CorridorOfOneClassIsAmbiguousUntilATransition)
{
  // A 2 m wide asphalt path along y = 9 through grass, turning to cobblestones at x = 30.
  const ClassAt world = [](double x, double y) { return std::abs(y - 9.0) > 1.0 ? 2 : (x < 30.0 ? 0 : 1); };
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 40.0, 18.0);
  MonteCarloLocalizationParameters parameters;
  parameters.initial_sigma_m = 0.3;
  parameters.alpha_slow = 0.0; // random particles would hide the spread along the path
  MonteCarloLocalization mcl(map, worldClasses(), parameters);
  std::vector<Pose2d> truth;
  for (double x = 2.0; x < 36.0; x += 0.1)
    truth.emplace_back(x, 9.0, 0.0);
  mcl.initializeAround(truth.front());
  const std::vector<LocalizationResult> results = drive(mcl, world, truth);
  const auto sigma = [&](double x, int axis) {
    const std::size_t k = static_cast<std::size_t>(std::lround((x - 2.0) / 0.1));
    return std::sqrt(results[k].spread(axis, axis));
  };
  // Along the path only the motion noise acts: σ_x² ≈ σ_0² + α3 (0.1 m)² per frame (230 frames
  // to x = 25); across it the edges hold the spread.
  EXPECT_NEAR(sigma(25.0, 0), std::sqrt(0.3 * 0.3 + parameters.motion.alpha3 * 0.01 * 230), 0.15);
  EXPECT_GT(sigma(25.0, 0), 1.6 * sigma(5.0, 0));
  EXPECT_LT(sigma(25.0, 1), 0.15);
  // The cobblestones, in view from x = 27 on, collapse it.
  EXPECT_LT(sigma(29.5, 0), 0.5 * sigma(25.0, 0));
  for (double x = 29.5; x < 35.0; x += 0.5)
    EXPECT_LT(std::abs(results[static_cast<std::size_t>(std::lround((x - 2.0) / 0.1))].pose.x() - x), 0.3) << x;
}

TEST(MonteCarloLocalization, RecoversWhenKidnapped)
{
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalization mcl(map, worldClasses());
  std::vector<Pose2d> truth = circle(0.0, 15.0);
  const int kidnap_at = static_cast<int>(truth.size());
  const std::vector<Pose2d> after = circle(35.0, 45.0); // carried 20 m along the circle
  truth.insert(truth.end(), after.begin(), after.end());
  mcl.initializeAround(truth.front());
  const std::vector<LocalizationResult> results = drive(mcl, world, truth, 3, kidnap_at);
  EXPECT_LT(positionError(results[static_cast<std::size_t>(kidnap_at) - 1], truth[static_cast<std::size_t>(kidnap_at) - 1]), 0.5);
  EXPECT_GT(positionError(results[static_cast<std::size_t>(kidnap_at)], truth[static_cast<std::size_t>(kidnap_at)]), 5.0);
  int injected = 0;
  for (const LocalizationResult& result : results)
    injected += result.injected;
  EXPECT_GT(injected, 0);
  for (std::size_t k = truth.size() - 50; k < truth.size(); ++k)
    ASSERT_LT(positionError(results[k], truth[k]), 1.0) << "frame " << k;
}

TEST(MonteCarloLocalization, DisplaceMovesEveryParticleRigidly)
{
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 50;
  MonteCarloLocalization mcl(map, worldClasses(), parameters);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { mcl.displace(Eigen::Isometry2d::Identity()); }),
            "[pcl_terrain::MonteCarloLocalization::displace] no particles; expected initializeAround() or "
            "initializeGlobally() first");
  mcl.initializeAround(Pose2d(10.0, 10.0, 0.5));
  const pcl_terrain::Particles before = mcl.particles();
  // A quarter turn about the origin, then 5 m along x: (x, y, θ) → (5 − y, x, θ + π/2).
  const Eigen::Isometry2d moved_T_current = Eigen::Translation2d(5.0, 0.0) * Eigen::Rotation2Dd(M_PI / 2.0);
  mcl.displace(moved_T_current);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_NEAR(mcl.particles()[i].x, 5.0 - before[i].y, 1e-9);
    EXPECT_NEAR(mcl.particles()[i].y, before[i].x, 1e-9);
    EXPECT_NEAR(mcl.particles()[i].theta, normalizeAngle(before[i].theta + M_PI / 2.0), 1e-9);
    EXPECT_EQ(mcl.particles()[i].weight, before[i].weight);
  }
  Eigen::Isometry2d not_finite = Eigen::Isometry2d::Identity();
  not_finite.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { mcl.displace(not_finite); }),
            "[pcl_terrain::MonteCarloLocalization::displace] moved_T_current is not finite");
}

TEST(MonteCarloLocalization, SeedMakesItDeterministic)
{
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 300;
  MonteCarloLocalization a(map, worldClasses(), parameters), b(map, worldClasses(), parameters);
  a.initializeGlobally();
  b.initializeGlobally();
  const std::vector<Pose2d> truth = circle(0.0, 3.0);
  EXPECT_EQ(drive(a, world, truth).back().pose, drive(b, world, truth).back().pose);
}

TEST(MonteCarloLocalization, KldSamplingShrinksAConvergedSet)
{
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 5000;
  parameters.kld.enabled = true;
  MonteCarloLocalization mcl(map, worldClasses(), parameters);
  mcl.initializeGlobally();
  const std::vector<Pose2d> truth = circle(0.0, 50.0);
  const std::vector<LocalizationResult> results = drive(mcl, world, truth);
  // Spread over the whole map the bound asks for the upper limit; converged into a few dozen
  // bins it asks for far fewer than the 5000 of the start.
  int most = 0;
  for (const LocalizationResult& result : results)
    most = std::max(most, result.particles);
  EXPECT_EQ(most, parameters.kld.max_particles);
  EXPECT_LT(results.back().particles, 3000);
  EXPECT_GE(results.back().particles, parameters.kld.min_particles);
  EXPECT_LT(positionError(results.back(), truth.back()), 0.5);
}

TEST(MonteCarloLocalization, EstimateIsTheMeanNearTheHeaviestParticle)
{
  // Without motion and observation the weights stay equal; a second update with an
  // observation that only one place explains makes that cluster the estimate.
  const ClassAt world = pcl_terrain_test::patchworkWorld();
  const TerrainMap map = pcl_terrain_test::makeWorldMap(world, 36.0, 36.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 400;
  parameters.initial_sigma_m = 0.05;
  parameters.initial_sigma_rad = 0.01;
  MonteCarloLocalization mcl(map, worldClasses(), parameters);
  mcl.initializeAround(Pose2d(10.0, 10.0, 0.3));
  const LocalizationResult result = mcl.update(Pose2d::Zero(), LocalizationObservation());
  EXPECT_NEAR(result.pose.x(), 10.0, 0.02);
  EXPECT_NEAR(result.pose.y(), 10.0, 0.02);
  EXPECT_NEAR(result.pose.z(), 0.3, 0.005);
  EXPECT_NEAR(std::sqrt(result.covariance(0, 0)), 0.05, 0.01);
  EXPECT_NEAR(result.estimate_weight, 1.0, 1e-9);
  EXPECT_FALSE(result.resampled);
  EXPECT_NEAR(result.effective_sample_size, 400.0, 1e-6);
}

TEST(MonteCarloLocalization, MapOfOtherClassesIsRefused)
{
  const TerrainMap map = pcl_terrain_test::makeWorldMap([](double, double) { return 0; }, 2.0, 2.0);
  EXPECT_EQ(errorMessage<InvalidInput>([&] { MonteCarloLocalization(map, {"asphalt", "grass"}); }),
            "[pcl_terrain::MonteCarloLocalization] the map's terrain classes (asphalt, cobblestones, grass, gravel, "
            "tiles) differ from the observations' (asphalt, grass); expected a map built with the same model");
  EXPECT_EQ(errorMessage<InvalidInput>([&] { MonteCarloLocalization(map, worldClasses(), {}, {"car", "stone"}); }),
            "[pcl_terrain::MonteCarloLocalization] the map has no object layer; expected one for observations of the "
            "object classes (car, stone), from a map built with objects (§6.6)");
  pcl_terrain::TerrainMapParameters with_objects;
  with_objects.class_names = worldClasses();
  with_objects.object_class_names = {"car", "stone"};
  TerrainMap object_map(with_objects, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(4, 3));
  object_map.observations()[0] = 1;
  EXPECT_EQ(errorMessage<InvalidInput>([&] { MonteCarloLocalization(object_map, worldClasses(), {}, {"bench", "car"}); }),
            "[pcl_terrain::MonteCarloLocalization] the map's object classes (car, stone) differ from the observations' "
            "(bench, car); expected a map built with the same model");
}

TEST(MonteCarloLocalization, EmptyMapIsRefused)
{
  pcl_terrain::TerrainMapParameters map_parameters;
  map_parameters.class_names = worldClasses();
  const TerrainMap map(map_parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(4, 3));
  EXPECT_EQ(errorMessage<InvalidInput>([&] { MonteCarloLocalization(map, worldClasses()); }),
            "[pcl_terrain::MonteCarloLocalization] the map (4 x 3 cells) has no cell with terrain data; expected a map "
            "built from frames");
}

TEST(MonteCarloLocalization, BadOdometryIsRefusedAndLeavesTheParticles)
{
  const TerrainMap map = pcl_terrain_test::makeWorldMap(pcl_terrain_test::patchworkWorld(), 36.0, 36.0);
  MonteCarloLocalization mcl(map, worldClasses());
  EXPECT_EQ(errorMessage<InvalidInput>([&] { mcl.update(Pose2d::Zero(), LocalizationObservation()); }),
            "[pcl_terrain::MonteCarloLocalization::update] no particles; expected initializeAround() or "
            "initializeGlobally() first");
  mcl.initializeAround(Pose2d(10.0, 10.0, 0.0));
  mcl.update(Pose2d(0.0, 0.0, 0.0), LocalizationObservation());
  const pcl_terrain::Particles before = mcl.particles();
  const std::string jump = errorMessage<InvalidInput>([&] { mcl.update(Pose2d(0.0, 5.0, 0.0), LocalizationObservation()); });
  EXPECT_NE(jump.find("odometry step of 5 m"), std::string::npos) << jump;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorMessage<InvalidInput>([&] { mcl.update(Pose2d(0.0, nan, 0.0), LocalizationObservation()); }),
            "[pcl_terrain::MonteCarloLocalization::update] odometry = (  0 nan   0); expected a finite pose");
  ASSERT_EQ(mcl.particles().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i)
    ASSERT_EQ(mcl.particles()[i].pose(), before[i].pose());
  // A later normal step is taken from the last accepted odometry.
  EXPECT_NO_THROW(mcl.update(Pose2d(0.1, 0.0, 0.0), LocalizationObservation()));
}

TEST(MonteCarloLocalization, InitialPoseOffTheMapIsRefused)
{
  const TerrainMap map = pcl_terrain_test::makeWorldMap(pcl_terrain_test::patchworkWorld(), 36.0, 36.0);
  MonteCarloLocalization mcl(map, worldClasses());
  EXPECT_EQ(errorMessage<InvalidInput>([&] { mcl.initializeAround(Pose2d(40.0, 2.0, 0.0)); }),
            "[pcl_terrain::MonteCarloLocalization::initializeAround] pose = (40  2  0); expected a finite position on "
            "the map [0 0] - [36 36]");
}

TEST(MonteCarloLocalizationParameters, InvalidFieldsAreNamed)
{
  const TerrainMap map = pcl_terrain_test::makeWorldMap([](double, double) { return 0; }, 2.0, 2.0);
  MonteCarloLocalizationParameters parameters;
  parameters.particles = 0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { MonteCarloLocalization(map, worldClasses(), parameters); }),
            "[pcl_terrain::MonteCarloLocalizationParameters] particles = 0; expected >= 1");
  parameters = MonteCarloLocalizationParameters();
  parameters.alpha_fast = 0.0001;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { MonteCarloLocalization(map, worldClasses(), parameters); }),
            "[pcl_terrain::MonteCarloLocalizationParameters] alpha_fast = 0.0001; expected in [0.001, 1]");
  parameters = MonteCarloLocalizationParameters();
  parameters.weighting.kappa = 2.0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { MonteCarloLocalization(map, worldClasses(), parameters); }),
            "[pcl_terrain::ParticleWeightingParameters] weighting.kappa = 2; expected in [0, 1]");
  parameters = MonteCarloLocalizationParameters();
  parameters.kld.enabled = true;
  parameters.particles = 20000;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { MonteCarloLocalization(map, worldClasses(), parameters); }),
            "[pcl_terrain::MonteCarloLocalizationParameters] particles = 20000; expected in [500, 10000]");
}

} // namespace
