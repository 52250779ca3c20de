// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/segmentation/ground_plane.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

namespace {

using pcl_terrain::GroundPlane;

constexpr float pi = 3.14159265358979f;
constexpr float deg = pi / 180.0f;

// Two unit vectors orthogonal to `normal` and to each other: a basis of the plane's directions.
std::pair<Eigen::Vector3f, Eigen::Vector3f>
planeDirections(const Eigen::Vector3f& normal)
{
  const Eigen::Vector3f helper =
      std::abs(normal.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = normal.cross(helper).normalized();
  return {u, normal.cross(u).normalized()};
}

TEST(GroundPlane, FromCoefficientsNormalizesAndOrientsTowardsThePlane)
{
  // 2z + 1 = 0 is z = -0.5: below the origin, so n points down and d = 0.5, whatever the sign.
  for (const float sign : {1.0f, -1.0f}) {
    const GroundPlane plane = GroundPlane::fromCoefficients(sign * Eigen::Vector4f(0, 0, 2, 1));
    EXPECT_NEAR(plane.normal.x(), 0.0f, 1e-6f);
    EXPECT_NEAR(plane.normal.y(), 0.0f, 1e-6f);
    EXPECT_NEAR(plane.normal.z(), -1.0f, 1e-6f);
    EXPECT_NEAR(plane.distance, 0.5f, 1e-6f);
  }
  // A plane through the origin keeps the coefficients' direction.
  const GroundPlane through = GroundPlane::fromCoefficients({3, 0, 4, 0});
  EXPECT_NEAR(through.distance, 0.0f, 1e-6f);
  EXPECT_TRUE(through.normal.isApprox(Eigen::Vector3f(0.6f, 0.0f, 0.8f), 1e-6f));
}

TEST(GroundPlane, FromCoefficientsDescribesTheSamePlaneForRandomCoefficients)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> coefficient(-5.0f, 5.0f);
  std::uniform_real_distribution<float> along(-3.0f, 3.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector4f c(coefficient(rng), coefficient(rng), coefficient(rng), coefficient(rng));
    const GroundPlane plane = GroundPlane::fromCoefficients(c);
    EXPECT_NEAR(plane.normal.norm(), 1.0f, 1e-6f);
    EXPECT_GE(plane.distance, 0.0f);
    // The foot of the origin lies on the coefficients' plane, and n points from the origin to it.
    const Eigen::Vector3f foot = plane.distance * plane.normal;
    EXPECT_NEAR(c.head<3>().dot(foot) + c[3], 0.0f, 1e-4f * c.head<3>().norm());
    // Any point of the plane through the foot has height 0.
    const auto [u, v] = planeDirections(plane.normal);
    const Eigen::Vector3f point = foot + along(rng) * u + along(rng) * v;
    EXPECT_NEAR(plane.heightOf(point), 0.0f, 1e-4f);
  }
}

TEST(GroundPlane, FromCoefficientsRejectsDegenerateCoefficients)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(GroundPlane::fromCoefficients({0, 0, 0, 1}), pcl_terrain::InvalidInput);
  EXPECT_THROW(GroundPlane::fromCoefficients({0, nan, 1, 1}), pcl_terrain::InvalidInput);
  EXPECT_THROW(GroundPlane::fromCoefficients({0, 0, 1, std::numeric_limits<float>::infinity()}),
               pcl_terrain::InvalidInput);
  try {
    GroundPlane::fromCoefficients({0, 0, 0, 1});
  }
  catch (const pcl_terrain::InvalidInput& error) {
    EXPECT_NE(error.message().find("do not describe a plane"), std::string::npos) << error.message();
  }
}

TEST(GroundPlane, FromMountingGivesHeightAndTiltedNormal)
{
  // Pitched 25° nose down: the ground lies below and ahead, n = (sin 25°, 0, −cos 25°).
  const GroundPlane pitched = GroundPlane::fromMounting(0.5f, 25.0f * deg, 0.0f);
  EXPECT_FLOAT_EQ(pitched.distance, 0.5f);
  EXPECT_NEAR(pitched.normal.x(), std::sin(25.0f * deg), 1e-6f);
  EXPECT_NEAR(pitched.normal.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(pitched.normal.z(), -std::cos(25.0f * deg), 1e-6f);

  // Rolled left side up by 10°: the ground lies to the right, n = (0, −sin 10°, −cos 10°).
  const GroundPlane rolled = GroundPlane::fromMounting(1.2f, 0.0f, 10.0f * deg);
  EXPECT_FLOAT_EQ(rolled.distance, 1.2f);
  EXPECT_TRUE(rolled.normal.isApprox(
      Eigen::Vector3f(0.0f, -std::sin(10.0f * deg), -std::cos(10.0f * deg)), 1e-6f));

  // Level: straight down.
  const GroundPlane level = GroundPlane::fromMounting(0.3f, 0.0f, 0.0f);
  EXPECT_TRUE(level.normal.isApprox(Eigen::Vector3f(0.0f, 0.0f, -1.0f), 1e-6f));
}

TEST(GroundPlane, FromMountingPutsThePointStraightBelowOnThePlane)
{
  // The sensor sees the world through world_R_sensor = Ry(pitch) Rx(roll); the point h straight
  // below it in the world is at sensor_R_world (0, 0, −h), on the ground: height 0.
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> angle(-40.0f * deg, 40.0f * deg);
  std::uniform_real_distribution<float> height(0.1f, 3.0f);
  for (int trial = 0; trial < 100; ++trial) {
    const float pitch = angle(rng), roll = angle(rng), h = height(rng);
    const Eigen::Matrix3f world_R_sensor =
        (Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) * Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX()))
            .toRotationMatrix();
    const GroundPlane plane = GroundPlane::fromMounting(h, pitch, roll);
    const Eigen::Vector3f below = world_R_sensor.transpose() * Eigen::Vector3f(0.0f, 0.0f, -h);
    EXPECT_NEAR(plane.heightOf(below), 0.0f, 1e-5f);
    // A point 1 m above the ground in the world is 1 m above the plane.
    const Eigen::Vector3f above = world_R_sensor.transpose() * Eigen::Vector3f(2.0f, -1.0f, 1.0f - h);
    EXPECT_NEAR(plane.heightOf(above), 1.0f, 1e-5f);
  }
}

TEST(GroundPlane, GroundFromSensorMapsOriginAbovePlaneAndPlaneToZeroHeight)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> angle(-40.0f * deg, 40.0f * deg);
  std::uniform_real_distribution<float> height(0.1f, 3.0f);
  std::uniform_real_distribution<float> along(-5.0f, 5.0f);
  for (int trial = 0; trial < 100; ++trial) {
    const GroundPlane plane = GroundPlane::fromMounting(height(rng), angle(rng), angle(rng));
    const Eigen::Isometry3f ground_T_sensor = plane.groundFromSensor();
    const Eigen::Matrix3f rotation = ground_T_sensor.linear();
    EXPECT_TRUE((rotation.transpose() * rotation).isApprox(Eigen::Matrix3f::Identity(), 1e-5f));
    EXPECT_NEAR(rotation.determinant(), 1.0f, 1e-5f);

    // The sensor origin sits at (0, 0, d).
    const Eigen::Vector3f origin = ground_T_sensor * Eigen::Vector3f::Zero();
    EXPECT_TRUE(origin.isApprox(Eigen::Vector3f(0.0f, 0.0f, plane.distance), 1e-5f)) << origin.transpose();

    // Plane points map to z = 0 and every point's z is its height above the plane.
    const auto [u, v] = planeDirections(plane.normal);
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3f on_plane = plane.distance * plane.normal + along(rng) * u + along(rng) * v;
      EXPECT_NEAR((ground_T_sensor * on_plane).z(), 0.0f, 1e-4f);
      const float h = along(rng);
      const Eigen::Vector3f off_plane = on_plane - h * plane.normal;
      EXPECT_NEAR((ground_T_sensor * off_plane).z(), h, 1e-4f);
      EXPECT_NEAR(plane.heightOf(off_plane), h, 1e-4f);
    }

    // x forward: the sensor's x axis stays in the ground frame's x–z plane, pointing forward.
    const Eigen::Vector3f x_axis = rotation * Eigen::Vector3f::UnitX();
    EXPECT_NEAR(x_axis.y(), 0.0f, 1e-5f);
    EXPECT_GT(x_axis.x(), 0.0f);
  }
}

TEST(GroundPlane, GroundFromSensorOfPitchedMountingTiltsOnlyX)
{
  // Pitched 25° down: the sensor's x axis points forward and 25° down, y stays left.
  const Eigen::Isometry3f ground_T_sensor =
      GroundPlane::fromMounting(0.5f, 25.0f * deg, 0.0f).groundFromSensor();
  const Eigen::Matrix3f rotation = ground_T_sensor.linear();
  EXPECT_TRUE((rotation * Eigen::Vector3f::UnitX())
                  .isApprox(Eigen::Vector3f(std::cos(25.0f * deg), 0.0f, -std::sin(25.0f * deg)), 1e-5f));
  EXPECT_TRUE((rotation * Eigen::Vector3f::UnitY()).isApprox(Eigen::Vector3f::UnitY(), 1e-5f));
  EXPECT_TRUE(ground_T_sensor.translation().isApprox(Eigen::Vector3f(0.0f, 0.0f, 0.5f), 1e-6f));
}

TEST(GroundPlane, GroundFromSensorHandlesSensorLookingStraightDown)
{
  // The x axis is perpendicular to the plane: the frame is still a proper rigid transform with
  // the origin at height d and the plane at z = 0.
  const GroundPlane plane = GroundPlane::fromMounting(0.8f, 90.0f * deg, 0.0f);
  const Eigen::Isometry3f ground_T_sensor = plane.groundFromSensor();
  EXPECT_NEAR(ground_T_sensor.linear().determinant(), 1.0f, 1e-5f);
  EXPECT_TRUE(ground_T_sensor.translation().isApprox(Eigen::Vector3f(0.0f, 0.0f, 0.8f), 1e-5f));
  EXPECT_NEAR((ground_T_sensor * (0.8f * plane.normal)).z(), 0.0f, 1e-5f);
}

} // namespace
