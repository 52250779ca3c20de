// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using Tracker = pcl_terrain::GroundPlaneTracker<pcl::PointXYZI>;
using pcl_terrain::GroundPlane;
using pcl_terrain::GroundPlaneEstimate;
using pcl_terrain::SensorMounting;

constexpr float degree = 3.14159265358979f / 180.0f;

// Builds a sensor-frame cloud from surfaces described in the ground frame of a known mounting.
class Scene {
public:
  Scene(const SensorMounting& mounting, std::uint32_t seed)
  : truth_(GroundPlane::fromMounting(mounting.height_m, mounting.pitch_rad, mounting.roll_rad))
  , sensor_T_ground_(truth_.groundFromSensor().inverse())
  , cloud_(pcl::make_shared<Cloud>())
  , rng_(seed)
  {
    cloud_->is_dense = true;
  }

  // `count` points on the ground in x ∈ [x0, x1), y ∈ [y0, y1), heights N(0, sigma²); returns
  // the injected heights.
  std::vector<float>
  addGround(int count, float x0, float x1, float y0, float y1, float sigma)
  {
    std::uniform_real_distribution<float> x(x0, x1), y(y0, y1);
    std::normal_distribution<float> noise(0.0f, sigma);
    std::vector<float> heights;
    for (int i = 0; i < count; ++i) {
      heights.push_back(sigma > 0.0f ? noise(rng_) : 0.0f);
      add({x(rng_), y(rng_), heights.back()});
    }
    return heights;
  }

  // `count` points on the vertical plane x = x_wall, y ∈ [y0, y1), z ∈ [z0, z1).
  void
  addWall(int count, float x_wall, float y0, float y1, float z0, float z1)
  {
    std::uniform_real_distribution<float> y(y0, y1), z(z0, z1);
    for (int i = 0; i < count; ++i)
      add({x_wall, y(rng_), z(rng_)});
  }

  // `count` points uniformly inside a box (an obstacle, a bush: no plane).
  void
  addBlob(int count, const Eigen::Vector3f& min_corner, const Eigen::Vector3f& max_corner)
  {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < count; ++i)
      add(min_corner + (max_corner - min_corner).cwiseProduct(Eigen::Vector3f(unit(rng_), unit(rng_), unit(rng_))));
  }

  Cloud::Ptr
  cloud() const
  {
    return cloud_;
  }
  const GroundPlane&
  truth() const
  {
    return truth_;
  }

private:
  void
  add(const Eigen::Vector3f& ground_point)
  {
    pcl::PointXYZI point;
    point.getVector3fMap() = sensor_T_ground_ * ground_point;
    point.intensity = 0.5f;
    cloud_->push_back(point);
  }

  GroundPlane truth_;
  Eigen::Isometry3f sensor_T_ground_;
  Cloud::Ptr cloud_;
  std::mt19937 rng_;
};

float
angleBetweenDeg(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0f, 1.0f)) / degree;
}

GroundPlaneEstimate
segment(Tracker& tracker, const Cloud::ConstPtr& cloud)
{
  tracker.setInputCloud(cloud);
  GroundPlaneEstimate estimate;
  tracker.segment(estimate);
  return estimate;
}

Tracker::Parameters
withMounting(const SensorMounting& mounting)
{
  Tracker::Parameters parameters;
  parameters.mounting = mounting;
  return parameters;
}

double
sampleVariance(const std::vector<float>& values)
{
  double sum = 0.0, squares = 0.0;
  for (const float v : values) {
    sum += v;
    squares += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(values.size());
  return squares / n - (sum / n) * (sum / n);
}

// --- accuracy ------------------------------------------------------------------------------------

TEST(GroundPlaneTracker, RecoversTiltedPlaneWithinOneCentimetreAndHalfADegree)
{
  const SensorMounting true_mounting{0.62f, 18.0f * degree, -4.0f * degree};
  const float sigma = 0.01f;
  Scene scene(true_mounting, 42);
  const std::vector<float> noise = scene.addGround(1500, 0.3f, 2.5f, -1.2f, 1.2f, sigma);
  for (const bool with_mounting : {true, false}) {
    SCOPED_TRACE(with_mounting ? "initialized from a mounting 1 cm / 1° off" : "no mounting");
    Tracker tracker(with_mounting ? withMounting({0.61f, 19.0f * degree, -3.0f * degree}) : Tracker::Parameters());
    const GroundPlaneEstimate estimate = segment(tracker, scene.cloud());
    ASSERT_TRUE(estimate.fitted);
    EXPECT_TRUE(estimate.reference_updated);
    EXPECT_EQ(estimate.candidates, 1500u);
    EXPECT_FLOAT_EQ(estimate.candidate_fraction, 1.0f);
    EXPECT_LT(angleBetweenDeg(estimate.plane.normal, scene.truth().normal), 0.5f);
    EXPECT_NEAR(estimate.plane.distance, true_mounting.height_m, 0.01f);
    // The residual heights of a least-squares plane scatter like the injected noise.
    EXPECT_NEAR(estimate.height_variance, sampleVariance(noise), 0.05 * sampleVariance(noise));
    EXPECT_NEAR(estimate.height_variance, sigma * sigma, 0.15 * sigma * sigma);
    EXPECT_TRUE(estimate.ground_T_sensor.isApprox(estimate.plane.groundFromSensor()));
  }
}

TEST(GroundPlaneTracker, EstimateIsConsistentWithBruteForce)
{
  Scene scene({0.5f, 25.0f * degree, 0.0f}, 7);
  scene.addGround(800, 0.3f, 3.0f, -1.5f, 1.5f, 0.02f);
  scene.addBlob(300, {1.0f, -0.5f, 0.05f}, {1.5f, 0.5f, 0.8f}); // a bush, partly near the ground
  const Tracker::Parameters parameters = withMounting({0.5f, 25.0f * degree, 0.0f});
  Tracker tracker(parameters);
  const GroundPlane reference = *tracker.referencePlane();
  const GroundPlaneEstimate estimate = segment(tracker, scene.cloud());
  ASSERT_TRUE(estimate.reference_updated);

  // |P̄|: the points within d_min of the reference plane.
  std::vector<char> is_candidate(scene.cloud()->size(), 0);
  std::size_t candidates = 0;
  for (std::size_t i = 0; i < scene.cloud()->size(); ++i)
    if (std::abs(reference.heightOf((*scene.cloud())[i].getVector3fMap())) <= parameters.candidate_distance) {
      is_candidate[i] = 1;
      ++candidates;
    }
  EXPECT_EQ(estimate.candidates, candidates);
  EXPECT_FLOAT_EQ(estimate.candidate_fraction,
                  static_cast<float>(candidates) / static_cast<float>(scene.cloud()->size()));

  // Inliers are candidates within the MSAC distance of the fit; the variance is theirs.
  double sum = 0.0, squares = 0.0;
  for (const auto index : estimate.inliers) {
    EXPECT_TRUE(is_candidate[index]) << "inlier " << index << " is no candidate";
    const double h = estimate.plane.heightOf((*scene.cloud())[index].getVector3fMap());
    EXPECT_LE(std::abs(h), parameters.msac_distance + 1e-5);
    sum += h;
    squares += h * h;
  }
  const double n = static_cast<double>(estimate.inliers.size());
  EXPECT_NEAR(estimate.height_variance, squares / n - (sum / n) * (sum / n), 1e-7);
}

// --- step 2 is PCL's MSAC, bit for bit ----------------------------------------------------------

// pcl::SACSegmentation with the tracker's settings on the given points.
bool
stockFit(const Cloud::ConstPtr& cloud, const pcl::Indices& indices, pcl::Indices& inliers, GroundPlane& plane)
{
  pcl::SACSegmentation<pcl::PointXYZI> msac;
  msac.setModelType(pcl::SACMODEL_PLANE);
  msac.setMethodType(pcl::SAC_MSAC);
  msac.setDistanceThreshold(Tracker::Parameters().msac_distance);
  msac.setMaxIterations(Tracker::Parameters().max_iterations);
  msac.setOptimizeCoefficients(true);
  msac.setInputCloud(cloud);
  msac.setIndices(pcl::make_shared<pcl::Indices>(indices));
  pcl::PointIndices point_indices;
  pcl::ModelCoefficients coefficients;
  msac.segment(point_indices, coefficients);
  inliers = point_indices.indices;
  if (coefficients.values.size() != 4 || inliers.size() < 3)
    return false;
  plane = GroundPlane::fromCoefficients(Eigen::Vector4f::Map(coefficients.values.data()));
  return true;
}

// The tracker reimplements PCL's MSAC for speed (same random sequence, same arithmetic); its
// inliers and plane must be exactly PCL's, on easy and on hard inputs.
TEST(GroundPlaneTracker, FitIsExactlyPclSacSegmentationMsac)
{
  std::mt19937 rng{42};
  std::uniform_int_distribution<int> ground_count(0, 600), clutter_count(0, 600);
  std::uniform_real_distribution<float> noise(0.0f, 0.08f), height(0.2f, 2.0f), pitch(-30.0f, 40.0f);
  int compared = 0, without_plane = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const SensorMounting mounting{height(rng), pitch(rng) * degree, 0.3f * pitch(rng) * degree};
    Scene scene(mounting, 1000 + trial);
    scene.addGround(trial < 5 ? trial : ground_count(rng), 0.3f, 3.0f, -1.5f, 1.5f, noise(rng));
    scene.addBlob(clutter_count(rng), {0.5f, -1.5f, 0.0f}, {3.0f, 1.5f, 1.5f});
    if (trial % 3 == 0)
      scene.addWall(200, 2.5f, -1.0f, 1.0f, 0.0f, 1.5f);
    if (trial % 7 == 0 && !scene.cloud()->empty()) // duplicates: samples PCL rejects as collinear
      for (int i = 0; i < 30; ++i)
        scene.cloud()->push_back((*scene.cloud())[0]);
    if (trial < 2) { // no plane at all: two points, or points on a line
      scene.cloud()->clear();
      for (int i = 0; i < (trial == 0 ? 2 : 40); ++i)
        scene.cloud()->push_back(pcl_terrain_test::makePoint(0.1f * static_cast<float>(i), 0.05f * static_cast<float>(i), -0.5f));
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(scene.cloud()->size()) + " points");

    pcl::Indices all(scene.cloud()->size());
    std::iota(all.begin(), all.end(), 0);
    pcl::Indices stock_inliers;
    GroundPlane stock_plane;
    const bool stock_found = scene.cloud()->size() >= 3 && stockFit(scene.cloud(), all, stock_inliers, stock_plane);

    // Without a reference, every point is a candidate.
    Tracker fresh;
    fresh.setInputCloud(scene.cloud());
    GroundPlaneEstimate estimate;
    try {
      fresh.segment(estimate);
    }
    catch (const pcl_terrain::InvalidInput&) {
      EXPECT_FALSE(stock_found) << "the tracker found no plane where PCL did";
      ++without_plane;
      continue;
    }
    ASSERT_EQ(estimate.fitted, stock_found);
    if (!stock_found)
      continue;
    ++compared;
    EXPECT_EQ(estimate.inliers, stock_inliers);
    EXPECT_EQ(estimate.plane.normal, stock_plane.normal);
    EXPECT_EQ(estimate.plane.distance, stock_plane.distance);

    // With a reference (the mounting), on the candidates near it.
    Tracker mounted(withMounting(mounting));
    const GroundPlane reference = *mounted.referencePlane();
    pcl::Indices candidates;
    for (const auto index : all)
      if (std::abs(reference.heightOf((*scene.cloud())[index].getVector3fMap())) <= 0.1f)
        candidates.push_back(index);
    const GroundPlaneEstimate near = segment(mounted, scene.cloud());
    pcl::Indices near_inliers;
    GroundPlane near_plane;
    const bool near_found = candidates.size() >= 3 && stockFit(scene.cloud(), candidates, near_inliers, near_plane);
    ASSERT_EQ(near.fitted, near_found);
    if (near_found) {
      EXPECT_EQ(near.inliers, near_inliers);
    }
    if (near.reference_updated) { // otherwise the frame's plane is the reference, not the fit
      EXPECT_EQ(near.plane.normal, near_plane.normal);
      EXPECT_EQ(near.plane.distance, near_plane.distance);
    }
  }
  EXPECT_GT(compared, 45);
  EXPECT_GT(without_plane, 0);
}

// --- Fig. 4.6b: a wall larger than the ground --------------------------------------------------

TEST(GroundPlaneTracker, KeepsTheGroundWhereASingleFitPicksALargerWall)
{
  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  Scene scene(mounting, 42);
  scene.addGround(500, 0.3f, 1.9f, -1.5f, 1.5f, 0.01f);
  scene.addWall(1200, 2.0f, -1.5f, 1.5f, 0.0f, 2.0f); // more points than the ground
  const Cloud::Ptr cloud = scene.cloud();

  // A single unrestricted MSAC fit (the same model, method, threshold and iterations) picks the wall.
  pcl::SACSegmentation<pcl::PointXYZI> msac;
  msac.setModelType(pcl::SACMODEL_PLANE);
  msac.setMethodType(pcl::SAC_MSAC);
  msac.setDistanceThreshold(0.1);
  msac.setMaxIterations(100);
  msac.setOptimizeCoefficients(true);
  msac.setInputCloud(cloud);
  pcl::PointIndices single_inliers;
  pcl::ModelCoefficients single_coefficients;
  msac.segment(single_inliers, single_coefficients);
  ASSERT_EQ(single_coefficients.values.size(), 4u);
  const GroundPlane single =
      GroundPlane::fromCoefficients(Eigen::Vector4f::Map(single_coefficients.values.data()));
  EXPECT_GT(angleBetweenDeg(single.normal, scene.truth().normal), 85.0f) << "the single fit is not the wall";
  EXPECT_GT(single_inliers.indices.size(), 1000u);

  // So does a tracker without history: its first frame is an unrestricted fit (§4.3.2).
  Tracker fresh;
  EXPECT_GT(angleBetweenDeg(segment(fresh, cloud).plane.normal, scene.truth().normal), 85.0f);

  // A tracker with the mounting as reference keeps the ground. The foot of the wall (its lowest
  // 10 cm) lies within the MSAC distance of the ground and takes part in the least-squares
  // refinement, which tilts the fit by about 0.7°: still the ground, far from the wall's 90°.
  Tracker tracker(withMounting(mounting));
  const GroundPlaneEstimate estimate = segment(tracker, cloud);
  ASSERT_TRUE(estimate.fitted);
  EXPECT_TRUE(estimate.reference_updated);
  EXPECT_LT(angleBetweenDeg(estimate.plane.normal, scene.truth().normal), 1.5f);
  EXPECT_NEAR(estimate.plane.distance, mounting.height_m, 0.02f);
  // Its inliers are the ground and the foot of the wall, not the wall.
  std::size_t wall_inliers = 0;
  for (const auto index : estimate.inliers)
    wall_inliers += index >= 500 ? 1 : 0;
  EXPECT_LT(wall_inliers, 120u);
  EXPECT_GE(estimate.inliers.size() - wall_inliers, 490u);

  // And so does a tracker that learned the ground from earlier frames without a mounting.
  Tracker learned;
  Scene open_ground(mounting, 43);
  open_ground.addGround(800, 0.3f, 3.0f, -1.5f, 1.5f, 0.01f);
  for (int frame = 0; frame < 3; ++frame)
    ASSERT_TRUE(segment(learned, open_ground.cloud()).reference_updated);
  EXPECT_LT(angleBetweenDeg(segment(learned, cloud).plane.normal, scene.truth().normal), 1.5f);
}

// --- the running average (step 3 of §4.3.2) ---------------------------------------------------------

Eigen::Vector4f
parameters4(const GroundPlane& plane)
{
  Eigen::Vector4f p;
  p << plane.normal, plane.distance;
  return p;
}

// The reference plane as GroundPlaneTracker::referencePlane() reads it from (ā, b̄, c̄, d̄).
GroundPlane
normalized(const Eigen::Vector4f& p)
{
  GroundPlane plane;
  const float norm = p.head<3>().norm();
  plane.normal = p.head<3>() / norm;
  plane.distance = p[3] / norm;
  return plane;
}

void
expectSamePlane(const GroundPlane& actual, const GroundPlane& expected, float tolerance)
{
  EXPECT_NEAR(actual.normal.x(), expected.normal.x(), tolerance);
  EXPECT_NEAR(actual.normal.y(), expected.normal.y(), tolerance);
  EXPECT_NEAR(actual.normal.z(), expected.normal.z(), tolerance);
  EXPECT_NEAR(actual.distance, expected.distance, tolerance);
}

TEST(GroundPlaneTracker, ReferenceIsTheMeanOfTheAcceptedFits)
{
  Tracker tracker(withMounting({0.5f, 25.0f * degree, 0.0f}));
  std::vector<Eigen::Vector4f> accepted;
  for (int frame = 0; frame < 8; ++frame) {
    // The robot shakes: each frame has its own true plane.
    const SensorMounting shaken{0.5f + 0.01f * static_cast<float>(frame % 3),
                                (25.0f + 0.4f * static_cast<float>(frame % 4)) * degree,
                                (0.3f * static_cast<float>(frame % 2)) * degree};
    Scene scene(shaken, 100 + frame);
    scene.addGround(400, 0.3f, 2.5f, -1.2f, 1.2f, 0.01f);
    if (frame == 4) // an obstacle-dominated frame: fitted, but not accepted
      scene.addBlob(3000, {0.8f, -1.0f, 0.3f}, {2.0f, 1.0f, 1.5f});
    const GroundPlaneEstimate estimate = segment(tracker, scene.cloud());
    ASSERT_TRUE(estimate.fitted);
    EXPECT_EQ(estimate.reference_updated, frame != 4);
    if (estimate.reference_updated)
      accepted.push_back(parameters4(estimate.plane));

    Eigen::Vector4f mean = Eigen::Vector4f::Zero();
    for (const auto& p : accepted)
      mean += p;
    mean /= static_cast<float>(accepted.size());
    SCOPED_TRACE("after frame " + std::to_string(frame));
    expectSamePlane(*tracker.referencePlane(), normalized(mean), 1e-5f);
  }
  EXPECT_EQ(accepted.size(), 7u);
}

TEST(GroundPlaneTracker, MaxAverageCountTurnsTheMeanIntoAMovingAverage)
{
  Tracker::Parameters parameters = withMounting({0.5f, 25.0f * degree, 0.0f});
  parameters.max_average_count = 2;
  Tracker tracker(parameters);
  Eigen::Vector4f expected = Eigen::Vector4f::Zero();
  for (int frame = 0; frame < 5; ++frame) {
    Scene scene({0.5f + 0.02f * static_cast<float>(frame), 25.0f * degree, 0.0f}, 200 + frame);
    scene.addGround(400, 0.3f, 2.5f, -1.2f, 1.2f, 0.005f);
    const GroundPlaneEstimate estimate = segment(tracker, scene.cloud());
    ASSERT_TRUE(estimate.reference_updated);
    // ā := ā + (a − ā)/k with k = 1, 2, 2, 2, …
    const float k = frame == 0 ? 1.0f : 2.0f;
    expected += (parameters4(estimate.plane) - expected) / k;
    SCOPED_TRACE("after frame " + std::to_string(frame));
    expectSamePlane(*tracker.referencePlane(), normalized(expected), 1e-5f);
  }
}

TEST(GroundPlaneTracker, MinCandidateFractionRejectsObstacleDominatedFrame)
{
  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  Tracker tracker(withMounting(mounting));
  Scene ground(mounting, 1);
  ground.addGround(600, 0.3f, 2.5f, -1.2f, 1.2f, 0.01f);
  ASSERT_TRUE(segment(tracker, ground.cloud()).reference_updated);
  const GroundPlane before = *tracker.referencePlane();

  // A large obstacle right in front: 100 ground points, 1000 well above the ground.
  Scene blocked({0.53f, 27.0f * degree, 1.0f * degree}, 2);
  blocked.addGround(100, 0.3f, 1.0f, -0.5f, 0.5f, 0.01f);
  blocked.addBlob(1000, {1.0f, -1.0f, 0.3f}, {1.6f, 1.0f, 1.5f});
  const GroundPlaneEstimate estimate = segment(tracker, blocked.cloud());
  EXPECT_TRUE(estimate.fitted);
  EXPECT_FALSE(estimate.reference_updated);
  EXPECT_EQ(estimate.candidates, 100u);
  EXPECT_FLOAT_EQ(estimate.candidate_fraction, 100.0f / 1100.0f);
  // The frame uses the reference, which did not move.
  expectSamePlane(estimate.plane, before, 0.0f);
  expectSamePlane(*tracker.referencePlane(), before, 0.0f);

  // The same frame is accepted with a lower threshold.
  Tracker::Parameters permissive = withMounting(mounting);
  permissive.min_candidate_fraction = 0.05f;
  Tracker accepting(permissive);
  EXPECT_TRUE(segment(accepting, blocked.cloud()).reference_updated);
}

TEST(GroundPlaneTracker, CandidateFractionEqualToThresholdIsAccepted)
{
  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  Scene scene(mounting, 3);
  scene.addGround(50, 0.3f, 2.0f, -1.0f, 1.0f, 0.0f);
  scene.addBlob(200, {1.0f, -1.0f, 0.5f}, {2.0f, 1.0f, 1.5f});
  Tracker::Parameters parameters = withMounting(mounting);
  parameters.min_candidate_fraction = 0.2f; // |P̄| / |P| = 50 / 250 = 0.2: "≥ m" accepts it
  Tracker tracker(parameters);
  const GroundPlaneEstimate estimate = segment(tracker, scene.cloud());
  EXPECT_FLOAT_EQ(estimate.candidate_fraction, 0.2f);
  EXPECT_TRUE(estimate.reference_updated);
}

// --- legitimate empty input and bad input ---------------------------------------------------------

TEST(GroundPlaneTracker, EmptyOrAllInvalidCloudGivesNoFitAndNoThrow)
{
  auto empty = pcl::make_shared<Cloud>();
  auto invalid = pcl::make_shared<Cloud>();
  invalid->resize(20);
  for (auto& p : *invalid)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  invalid->is_dense = false;

  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  const GroundPlane mounted = GroundPlane::fromMounting(0.5f, 25.0f * degree, 0.0f);
  for (const auto& cloud : {empty, invalid})
    for (const bool with_mounting : {true, false}) {
      SCOPED_TRACE(std::to_string(cloud->size()) + " points" + (with_mounting ? ", mounting" : ""));
      Tracker tracker(with_mounting ? withMounting(mounting) : Tracker::Parameters());
      GroundPlaneEstimate estimate;
      EXPECT_NO_THROW(estimate = segment(tracker, cloud));
      EXPECT_FALSE(estimate.fitted);
      EXPECT_FALSE(estimate.reference_updated);
      EXPECT_EQ(estimate.candidates, 0u);
      EXPECT_EQ(estimate.candidate_fraction, 0.0f);
      EXPECT_TRUE(estimate.inliers.empty());
      EXPECT_EQ(estimate.height_variance, 0.0f);
      EXPECT_EQ(tracker.referencePlane().has_value(), with_mounting);
      if (with_mounting)
        expectSamePlane(estimate.plane, mounted, 1e-6f);
    }
}

TEST(GroundPlaneTracker, NoPlaneAndNoReferenceThrowsInvalidInput)
{
  auto two_points = pcl::make_shared<Cloud>();
  two_points->resize(2);
  (*two_points)[1].x = 1.0f;
  auto collinear = pcl::make_shared<Cloud>();
  for (int i = 0; i < 30; ++i) {
    pcl::PointXYZI p;
    p.x = 0.1f * static_cast<float>(i);
    p.y = 0.0f;
    p.z = -0.5f;
    p.intensity = 1.0f;
    collinear->push_back(p);
  }
  for (const auto& cloud : {two_points, collinear}) {
    SCOPED_TRACE(std::to_string(cloud->size()) + " points");
    Tracker tracker;
    tracker.setInputCloud(cloud);
    GroundPlaneEstimate estimate;
    try {
      tracker.segment(estimate);
      ADD_FAILURE() << "no exception";
    }
    catch (const pcl_terrain::InvalidInput& error) {
      EXPECT_NE(error.message().find("no ground plane found"), std::string::npos) << error.message();
      EXPECT_NE(error.message().find(std::to_string(cloud->size()) + " finite points"), std::string::npos)
          << error.message();
    }
    // With a mounting there is a reference to fall back on.
    Tracker mounted(withMounting({0.5f, 0.0f, 0.0f}));
    GroundPlaneEstimate fallback;
    EXPECT_NO_THROW(fallback = segment(mounted, cloud));
    EXPECT_FALSE(fallback.fitted);
    EXPECT_NEAR(fallback.plane.distance, 0.5f, 1e-6f);
  }
}

TEST(GroundPlaneTracker, SegmentWithoutInputCloudThrows)
{
  Tracker tracker;
  GroundPlaneEstimate estimate;
  EXPECT_THROW(tracker.segment(estimate), pcl_terrain::InvalidParameter);
}

std::string
constructionError(const Tracker::Parameters& parameters)
{
  return pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { Tracker tracker(parameters); });
}

TEST(GroundPlaneTracker, InvalidParametersAreRejectedNamingTheField)
{
  struct Case {
    void (*set)(Tracker::Parameters&);
    const char* expected;
  };
  const Case cases[] = {
      {[](Tracker::Parameters& p) { p.candidate_distance = -1.0f; }, "candidate_distance = -1; expected >= 0"},
      {[](Tracker::Parameters& p) { p.msac_distance = 0.0f; }, "msac_distance = 0; expected > 0"},
      {[](Tracker::Parameters& p) { p.max_iterations = 0; }, "max_iterations = 0; expected in [1, 10000]"},
      {[](Tracker::Parameters& p) { p.max_iterations = 10001; }, "max_iterations = 10001; expected in [1, 10000]"},
      {[](Tracker::Parameters& p) { p.min_candidate_fraction = 1.5f; }, "min_candidate_fraction = 1.5; expected in [0, 1]"},
      {[](Tracker::Parameters& p) { p.min_candidate_fraction = -0.1f; }, "min_candidate_fraction = -0.1"},
      {[](Tracker::Parameters& p) { p.max_average_count = -1; }, "max_average_count = -1; expected >= 0"},
      {[](Tracker::Parameters& p) { p.mounting = SensorMounting{0.0f, 0.0f, 0.0f}; }, "mounting.height = 0; expected > 0"},
      {[](Tracker::Parameters& p) { p.candidate_distance = std::numeric_limits<float>::quiet_NaN(); },
       "candidate_distance = nan"},
  };
  for (const auto& c : cases) {
    Tracker::Parameters parameters;
    c.set(parameters);
    const std::string message = constructionError(parameters);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  // validate() names the field with the caller's prefix (a config reader passes its section).
  Tracker::Parameters parameters;
  parameters.msac_distance = -0.1f;
  try {
    parameters.validate("ground.");
    ADD_FAILURE() << "no exception";
  }
  catch (const pcl_terrain::InvalidParameter& error) {
    EXPECT_NE(error.message().find("ground.msac_distance = -0.1"), std::string::npos) << error.message();
  }
  EXPECT_NO_THROW(Tracker::Parameters().validate());
}

// --- the rest of the interface ---------------------------------------------------------------------

TEST(GroundPlaneTracker, ResetReturnsToTheMounting)
{
  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  Tracker tracker(withMounting(mounting));
  const GroundPlane initial = *tracker.referencePlane();
  Scene scene({0.55f, 22.0f * degree, 2.0f * degree}, 5);
  scene.addGround(400, 0.3f, 2.5f, -1.2f, 1.2f, 0.005f);
  segment(tracker, scene.cloud());
  EXPECT_GT(std::abs(tracker.referencePlane()->distance - initial.distance), 0.03f);
  tracker.reset();
  expectSamePlane(*tracker.referencePlane(), initial, 0.0f);

  Tracker unmounted;
  segment(unmounted, scene.cloud());
  ASSERT_TRUE(unmounted.referencePlane().has_value());
  unmounted.reset();
  EXPECT_FALSE(unmounted.referencePlane().has_value());
}

TEST(GroundPlaneTracker, HonoursIndices)
{
  const SensorMounting mounting{0.5f, 25.0f * degree, 0.0f};
  Scene scene(mounting, 42);
  scene.addGround(500, 0.3f, 1.9f, -1.5f, 1.5f, 0.01f);
  scene.addWall(1200, 2.0f, -1.5f, 1.5f, 0.0f, 2.0f);
  // Without a reference, restricting the input to the ground points finds the ground.
  auto ground_only = pcl::make_shared<pcl::Indices>(500);
  std::iota(ground_only->begin(), ground_only->end(), 0);
  Tracker tracker;
  tracker.setInputCloud(scene.cloud());
  tracker.setIndices(ground_only);
  GroundPlaneEstimate estimate;
  tracker.segment(estimate);
  EXPECT_EQ(estimate.candidates, 500u);
  EXPECT_LT(angleBetweenDeg(estimate.plane.normal, scene.truth().normal), 0.5f);
  for (const auto index : estimate.inliers)
    EXPECT_LT(index, 500);
}

TEST(GroundPlaneTracker, PointXYZInstantiationFindsThePlane)
{
  const SensorMounting mounting{0.4f, 10.0f * degree, 0.0f};
  Scene scene(mounting, 9);
  scene.addGround(300, 0.3f, 2.0f, -1.0f, 1.0f, 0.005f);
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *scene.cloud())
    cloud->push_back({p.x, p.y, p.z});
  pcl_terrain::GroundPlaneTracker<pcl::PointXYZ> tracker(withMounting(mounting));
  tracker.setInputCloud(cloud);
  GroundPlaneEstimate estimate;
  tracker.segment(estimate);
  EXPECT_TRUE(estimate.reference_updated);
  EXPECT_NEAR(estimate.plane.distance, 0.4f, 0.01f);
}

} // namespace
