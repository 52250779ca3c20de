// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/segmentation/ground_plane.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace {

using namespace pcl_terrain::simulation;

constexpr float deg = 3.14159265358979f / 180.0f;

// How far a point lies from the surface of a box (0 on it, positive inside and outside).
float
distanceToBoxSurface(const Eigen::Vector3f& p, const BoxObstacle& box)
{
  const Eigen::Vector3f below = box.min_corner - p;
  const Eigen::Vector3f above = p - box.max_corner;
  const Eigen::Vector3f outside = below.cwiseMax(above).cwiseMax(0.0f);
  if (outside.squaredNorm() > 0.0f)
    return outside.norm();
  return std::min(below.cwiseAbs().minCoeff(), above.cwiseAbs().minCoeff());
}

bool
sameBits(float a, float b)
{
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

// Same points to the bit (NaN included), same labels, same transform.
bool
identical(const SyntheticFrame& a, const SyntheticFrame& b)
{
  if (a.cloud.width != b.cloud.width || a.cloud.height != b.cloud.height || a.labels != b.labels ||
      !a.ground_T_sensor.isApprox(b.ground_T_sensor, 0.0f))
    return false;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    const auto& p = a.cloud[i];
    const auto& q = b.cloud[i];
    if (!sameBits(p.x, q.x) || !sameBits(p.y, q.y) || !sameBits(p.z, q.z) || !sameBits(p.intensity, q.intensity))
      return false;
  }
  return true;
}

TEST(ScanScene, CloudIsOrganizedOnTheFx6Grid)
{
  const SyntheticFrame frame = scanScene(SyntheticScene::campusPatch());
  EXPECT_EQ(frame.cloud.width, 29u);
  EXPECT_EQ(frame.cloud.height, 59u);
  EXPECT_TRUE(frame.cloud.isOrganized());
  EXPECT_FALSE(frame.cloud.is_dense);
  EXPECT_EQ(frame.labels.size(), 29u * 59u);
  const pcl_terrain::SensorMounting m = AngularScanOptions().mounting;
  EXPECT_TRUE(frame.ground_T_sensor.isApprox(
      pcl_terrain::GroundPlane::fromMounting(m.height_m, m.pitch_rad, m.roll_rad).groundFromSensor()));
}

TEST(ScanScene, EveryPointLiesOnTheRayOfItsPixel)
{
  // Column 0 looks left, row 0 up; azimuth spans 50°, elevation 60°.
  const SyntheticFrame frame = scanScene(SyntheticScene::campusPatch());
  int finite = 0;
  for (int row = 0; row < 59; ++row)
    for (int col = 0; col < 29; ++col) {
      const auto& p = frame.cloud.at(col, row);
      if (!pcl::isXYZFinite(p))
        continue;
      ++finite;
      const float azimuth = (0.5f - static_cast<float>(col) / 28.0f) * 50.0f * deg;
      const float elevation = (0.5f - static_cast<float>(row) / 58.0f) * 60.0f * deg;
      const Eigen::Vector3f ray(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                std::sin(elevation));
      EXPECT_TRUE(p.getVector3fMap().normalized().isApprox(ray, 1e-5f)) << "pixel " << col << ", " << row;
    }
  EXPECT_GT(finite, 1000);
}

// The campus scene scanned without outliers, so that every labelled point is where its label says.
struct CleanCampus {
  SyntheticScene scene = SyntheticScene::campusPatch();
  AngularScanOptions options = [] {
    AngularScanOptions o;
    o.outlier_fraction = 0.0f;
    return o;
  }();
  SyntheticFrame frame = scanScene(scene, options);
  int obstacle = static_cast<int>(scene.class_names.size());

  // The point in the ground frame.
  Eigen::Vector3f
  ground(std::size_t i) const
  {
    return frame.ground_T_sensor * frame.cloud[i].getVector3fMap();
  }
};

TEST(ScanScene, GroundPointsLieOnTheGroundPlaneOfTheirPatch)
{
  const CleanCampus campus;
  const auto& [scene, options, frame, obstacle] = campus;
  int ground = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    const int label = frame.labels[i];
    if (label == pcl_terrain::no_class || label == obstacle)
      continue;
    ++ground;
    ASSERT_GE(label, 0);
    ASSERT_LT(label, obstacle);
    const Eigen::Vector3f g = campus.ground(i);
    // Range noise and roughness move a point along its beam; their vertical part is at most
    // (range noise + roughness) per standard normal draw: 5 draws' worth is a generous bound.
    const float bound = 5.0f * (options.range_noise_m + scene.class_reflectance[label].roughness_m);
    EXPECT_LT(std::abs(g.z()), bound) << "point " << i << " of class " << scene.class_names[label];
    // Noise moves a point along its beam only, so the beam's intersection with the ground is
    // where the ray really hit: inside a patch of the point's class, or on background ground.
    const Eigen::Vector3f origin = frame.ground_T_sensor.translation();
    const Eigen::Vector3f hit = origin + (g - origin) * (origin.z() / (origin.z() - g.z()));
    bool in_patch = label == scene.background_class;
    for (const auto& patch : scene.patches)
      in_patch |= patch.class_index == label && hit.x() > patch.x_min - 1e-4f && hit.x() < patch.x_max + 1e-4f &&
                  hit.y() > patch.y_min - 1e-4f && hit.y() < patch.y_max + 1e-4f;
    EXPECT_TRUE(in_patch) << "point " << i << " hits " << hit.transpose() << ", labelled " << scene.class_names[label];
    EXPECT_GT(frame.cloud[i].intensity, 0.0f);
    EXPECT_LE(frame.cloud[i].intensity, 1.0f);
  }
  EXPECT_GT(ground, 800);
}

TEST(ScanScene, ObstaclePointsLieOnABoxSurface)
{
  const CleanCampus campus;
  int obstacles = 0;
  for (std::size_t i = 0; i < campus.frame.cloud.size(); ++i) {
    if (campus.frame.labels[i] != campus.obstacle)
      continue;
    ++obstacles;
    const Eigen::Vector3f g = campus.ground(i);
    float nearest = std::numeric_limits<float>::infinity();
    for (const auto& box : campus.scene.boxes)
      nearest = std::min(nearest, distanceToBoxSurface(g, box));
    EXPECT_LT(nearest, 5.0f * campus.options.range_noise_m) << "point " << i << " at " << g.transpose();
  }
  EXPECT_GT(obstacles, 20);
}

TEST(ScanScene, InvalidReturnsAndOutliersOccurAtTheConfiguredRates)
{
  AngularScanOptions options;
  options.invalid_fraction = 0.1f;
  options.outlier_fraction = 0.05f;
  const SyntheticFrame frame = scanScene(SyntheticScene::campusPatch(), options);
  // A pixel with a return is finite; invalid returns keep their position but have intensity 0;
  // outliers have an intensity but no class.
  int returns = 0, invalid = 0, outliers = 0, no_return = 0;
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    const auto& p = frame.cloud[i];
    if (!pcl::isXYZFinite(p)) {
      ++no_return;
      EXPECT_EQ(p.intensity, 0.0f);
      EXPECT_EQ(frame.labels[i], pcl_terrain::no_class);
      continue;
    }
    ++returns;
    if (p.intensity == 0.0f) {
      ++invalid;
      EXPECT_EQ(frame.labels[i], pcl_terrain::no_class);
    }
    else if (frame.labels[i] == pcl_terrain::no_class) {
      ++outliers;
      EXPECT_GE(p.getVector3fMap().norm(), options.min_range_m);
      EXPECT_LE(p.getVector3fMap().norm(), options.max_range_m);
    }
  }
  EXPECT_GT(no_return, 0); // the upper rows look over the scene
  // Binomial counts: within four standard deviations of the expectation.
  const double n = returns;
  const double p_invalid = options.invalid_fraction;
  const double p_outlier = (1.0 - options.invalid_fraction) * options.outlier_fraction;
  EXPECT_NEAR(invalid, n * p_invalid, 4.0 * std::sqrt(n * p_invalid * (1.0 - p_invalid)));
  EXPECT_NEAR(outliers, n * p_outlier, 4.0 * std::sqrt(n * p_outlier * (1.0 - p_outlier)));

  // Without them, every return is valid and labelled.
  options.invalid_fraction = 0.0f;
  options.outlier_fraction = 0.0f;
  const SyntheticFrame clean = scanScene(SyntheticScene::campusPatch(), options);
  for (std::size_t i = 0; i < clean.cloud.size(); ++i)
    if (pcl::isXYZFinite(clean.cloud[i])) {
      EXPECT_GT(clean.cloud[i].intensity, 0.0f);
      EXPECT_NE(clean.labels[i], pcl_terrain::no_class);
    }
}

TEST(ScanScene, RangeLimitsLeaveFarPixelsWithoutReturn)
{
  AngularScanOptions options;
  options.max_range_m = 2.0f;
  options.outlier_fraction = 0.0f;
  options.range_noise_m = 0.0f;
  const SyntheticScene scene = SyntheticScene::campusPatch();
  const SyntheticFrame frame = scanScene(scene, options);
  int finite = 0;
  for (const auto& p : frame.cloud)
    if (pcl::isXYZFinite(p)) {
      ++finite;
      // Roughness still moves points along the beam; campus roughness is at most 2.5 cm.
      EXPECT_LE(p.getVector3fMap().norm(), 2.0f + 5.0f * 0.025f / 0.2f);
    }
  const SyntheticFrame full = scanScene(scene, AngularScanOptions());
  int full_finite = 0;
  for (const auto& p : full.cloud)
    full_finite += pcl::isXYZFinite(p) ? 1 : 0;
  EXPECT_GT(finite, 100);
  EXPECT_LT(finite, full_finite);
}

TEST(ScanScene, IsDeterministicForASeedAndDiffersBetweenSeeds)
{
  const SyntheticScene scene = SyntheticScene::campusPatch();
  AngularScanOptions options;
  options.seed = 42;
  const SyntheticFrame first = scanScene(scene, options);
  const SyntheticFrame again = scanScene(scene, options);
  EXPECT_TRUE(identical(first, again));
  options.seed = 43;
  const SyntheticFrame other = scanScene(scene, options);
  EXPECT_FALSE(identical(first, other));
  // The seed changes the noise, not the geometry: the same pixels have returns.
  int differing_pixels = 0;
  for (std::size_t i = 0; i < first.cloud.size(); ++i) {
    EXPECT_EQ(pcl::isXYZFinite(first.cloud[i]), pcl::isXYZFinite(other.cloud[i])) << "pixel " << i;
    differing_pixels += first.cloud[i].intensity != other.cloud[i].intensity ? 1 : 0;
  }
  EXPECT_GT(differing_pixels, 1000);
}

TEST(ScanScene, InvalidOptionsAreRejectedNamingTheField)
{
  const SyntheticScene scene = SyntheticScene::campusPatch();
  const auto message = [&](auto&& change) {
    AngularScanOptions options;
    change(options);
    return pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { scanScene(scene, options); });
  };
  EXPECT_NE(message([](AngularScanOptions& o) { o.columns = 0; }).find("columns = 0; expected >= 1"), std::string::npos);
  EXPECT_NE(message([](AngularScanOptions& o) { o.rows = -3; }).find("rows = -3"), std::string::npos);
  EXPECT_NE(message([](AngularScanOptions& o) { o.max_range_m = 0.05f; }).find("max_range_m = 0.05; expected > 0.1"),
            std::string::npos);
  EXPECT_NE(message([](AngularScanOptions& o) { o.invalid_fraction = 1.5f; }).find("invalid_fraction = 1.5"),
            std::string::npos);
  EXPECT_NE(message([](AngularScanOptions& o) { o.outlier_fraction = -0.1f; }).find("outlier_fraction = -0.1"),
            std::string::npos);
  SyntheticScene broken = scene;
  broken.class_reflectance.pop_back();
  const std::string reflectance = pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { scanScene(broken); });
  EXPECT_NE(reflectance.find("5 classes but 4 reflectances"), std::string::npos) << reflectance;
}

} // namespace
