// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <kitti_scan.h>
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/filters/invalid_return_filter.h>
#include <pcl_terrain/filters/radius_outlier_filter.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <pcl/common/point_tests.h>
#include <pcl/filters/radius_outlier_removal.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;

struct Settings {
  double radius{0.15};
  int min_neighbours{3};
  bool negative{false};
  pcl::IndicesPtr indices; // null: all points
};

struct Outcome {
  pcl::Indices kept;
  pcl::Indices removed;
};

// Runs either filter with the same settings; pcl::RadiusOutlierRemoval and ours share the
// FilterIndices interface, so one function drives both.
template <typename Filter, typename PointT>
Outcome
run(Filter& filter, const typename pcl::PointCloud<PointT>::ConstPtr& cloud, const Settings& settings)
{
  filter.setInputCloud(cloud);
  filter.setRadiusSearch(settings.radius);
  filter.setMinNeighborsInRadius(settings.min_neighbours);
  filter.setNegative(settings.negative);
  if (settings.indices)
    filter.setIndices(settings.indices);
  Outcome outcome;
  filter.filter(outcome.kept);
  outcome.removed = *filter.getRemovedIndices();
  return outcome;
}

template <typename PointT>
Outcome
runOurs(const typename pcl::PointCloud<PointT>::ConstPtr& cloud, const Settings& settings,
        int window_half_size = 2)
{
  pcl_terrain::RadiusOutlierFilter<PointT> ours(true);
  ours.setWindowHalfSize(window_half_size);
  return run<pcl_terrain::RadiusOutlierFilter<PointT>, PointT>(ours, cloud, settings);
}

// PCL as the oracle. Debian's PCL 1.13 is built with assertions, and its k-d tree asserts on a
// non-finite query point (kdtree_flann.hpp: "Invalid (NaN, Inf) point coordinates given to
// radiusSearch!"); built without them, its radius search finds no neighbour for such a point and
// removes it. So PCL is asked only about the finite query points, and the non-finite ones are
// merged back in, at their place in the query order, as removed (kept under setNegative).
template <typename PointT>
Outcome
runPcl(const typename pcl::PointCloud<PointT>::ConstPtr& cloud, const Settings& settings)
{
  pcl::Indices queries;
  if (settings.indices)
    queries = *settings.indices;
  else {
    queries.resize(cloud->size());
    std::iota(queries.begin(), queries.end(), 0);
  }
  auto finite_queries = pcl::make_shared<pcl::Indices>();
  for (const auto index : queries)
    if (pcl::isXYZFinite((*cloud)[index]))
      finite_queries->push_back(index);

  pcl::RadiusOutlierRemoval<PointT> stock(true);
  Settings finite_settings = settings;
  finite_settings.indices = finite_queries;
  const Outcome finite_outcome =
      run<pcl::RadiusOutlierRemoval<PointT>, PointT>(stock, cloud, finite_settings);

  std::vector<char> kept(cloud->size(), 0);
  for (const auto index : finite_outcome.kept)
    kept[index] = 1;
  Outcome outcome;
  for (const auto index : queries) {
    const bool finite = pcl::isXYZFinite((*cloud)[index]);
    const bool output = finite ? kept[index] != 0 : settings.negative;
    (output ? outcome.kept : outcome.removed).push_back(index);
  }
  return outcome;
}

// Index-for-index equality of kept and removed indices, with the first difference reported.
void
expectSameOutcome(const Outcome& ours, const Outcome& pcl_outcome)
{
  EXPECT_EQ(ours.kept.size(), pcl_outcome.kept.size());
  EXPECT_EQ(ours.removed.size(), pcl_outcome.removed.size());
  const auto first_difference = [](const pcl::Indices& a, const pcl::Indices& b) {
    const auto n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i)
      if (a[i] != b[i])
        return "first difference at position " + std::to_string(i) + ": " + std::to_string(a[i]) +
               " (ours) vs " + std::to_string(b[i]) + " (PCL)";
    return std::string();
  };
  EXPECT_TRUE(ours.kept == pcl_outcome.kept) << "kept: " << first_difference(ours.kept, pcl_outcome.kept);
  EXPECT_TRUE(ours.removed == pcl_outcome.removed)
      << "removed: " << first_difference(ours.removed, pcl_outcome.removed);
}

// --- random unorganized clouds, parameterized ---------------------------------------------------

struct RandomCase {
  std::size_t size;
  float extent;
  double radius;
  int min_neighbours;
  bool dense; // PCL takes its nearest-k branch for dense clouds, its radius branch otherwise
};

std::ostream&
operator<<(std::ostream& out, const RandomCase& c)
{
  return out << c.size << " points in " << c.extent << " m, r = " << c.radius
             << ", m = " << c.min_neighbours << (c.dense ? ", dense" : ", not dense");
}

class RadiusOutlierFilterRandom : public ::testing::TestWithParam<RandomCase> {};

TEST_P(RadiusOutlierFilterRandom, MatchesPclIndexForIndex)
{
  const RandomCase& c = GetParam();
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(c.size, c.extent, rng);
  cloud->is_dense = c.dense;
  for (const bool negative : {false, true}) {
    SCOPED_TRACE(negative ? "negative" : "positive");
    Settings settings{c.radius, c.min_neighbours, negative, nullptr};
    const Outcome pcl_outcome = runPcl<pcl::PointXYZI>(cloud, settings);
    // Both outcomes occur, so the comparison says something about the decision rule.
    EXPECT_FALSE(pcl_outcome.kept.empty());
    EXPECT_FALSE(pcl_outcome.removed.empty());
    expectSameOutcome(runOurs<pcl::PointXYZI>(cloud, settings), pcl_outcome);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sizes,
    RadiusOutlierFilterRandom,
    ::testing::Values(RandomCase{50, 1.0f, 0.2, 1, true},
                      RandomCase{300, 2.0f, 0.15, 3, true},
                      RandomCase{300, 2.0f, 0.15, 3, false},
                      RandomCase{2000, 3.0f, 0.1, 2, true},
                      RandomCase{2000, 3.0f, 0.25, 8, false},
                      RandomCase{6000, 5.0f, 0.15, 3, true},
                      RandomCase{6000, 5.0f, 0.4, 20, false},
                      RandomCase{1000, 100.0f, 5.0, 4, true}));

// --- distances exactly at the radius --------------------------------------------------------------

// On a lattice of spacing 0.25 m (exact in binary) the neighbours lie at exactly r = 0.25 m.
// PCL counts them for dense clouds (nearest-k branch: d² <= r²) and not for the others (FLANN's
// radius search: d² < r²); ours must do the same.
TEST(RadiusOutlierFilter, MatchesPclForNeighboursExactlyAtRadius)
{
  auto cloud = pcl::make_shared<Cloud>();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 4; ++k) {
        pcl::PointXYZI point;
        point.x = 0.25f * static_cast<float>(i);
        point.y = 0.25f * static_cast<float>(j);
        point.z = 0.25f * static_cast<float>(k);
        point.intensity = 1.0f;
        cloud->push_back(point);
      }
  for (const bool dense : {true, false})
    for (const double radius : {0.25, 0.25 * std::sqrt(2.0), 0.15 + 0.1})
      for (const int m : {1, 3, 4, 6}) {
        SCOPED_TRACE((dense ? "dense, r = " : "not dense, r = ") + std::to_string(radius) +
                     ", m = " + std::to_string(m));
        cloud->is_dense = dense;
        const Settings settings{radius, m, false, nullptr};
        expectSameOutcome(runOurs<pcl::PointXYZI>(cloud, settings),
                          runPcl<pcl::PointXYZI>(cloud, settings));
      }
}

// --- organized clouds --------------------------------------------------------------------------

// The FX6-like frame of the simulator, invalid returns set to NaN in place (as the pipeline does).
Cloud::Ptr
organizedFrame(std::uint32_t seed)
{
  pcl_terrain::simulation::AngularScanOptions options;
  options.seed = seed;
  options.outlier_fraction = 0.05f;
  const auto frame = pcl_terrain::simulation::scanScene(
      pcl_terrain::simulation::SyntheticScene::campusPatch(), options);
  auto input = pcl::make_shared<Cloud>(frame.cloud);
  pcl_terrain::InvalidReturnFilter<pcl::PointXYZI> invalid;
  invalid.setInputCloud(input);
  invalid.setKeepOrganized(true);
  auto valid = pcl::make_shared<Cloud>();
  invalid.filter(*valid);
  return valid;
}

// PCL would search an organized cloud with pcl::search::OrganizedNeighbor, which is exact only
// for clouds from a projective (pinhole) sensor; the FX6's angular grid is not one, so PCL's own
// result on the organized cloud is approximate. The oracle is therefore PCL on an unorganized copy
// (same points, same order, k-d tree search), which is what "the same cloud" means for the result.
TEST(RadiusOutlierFilter, MatchesPclOnOrganizedSyntheticFrame)
{
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    const Cloud::Ptr frame = organizedFrame(seed);
    ASSERT_TRUE(frame->isOrganized());
    ASSERT_EQ(frame->width, 29u);
    ASSERT_EQ(frame->height, 59u);
    const Cloud::Ptr unorganized = pcl_terrain_test::unorganizedCopy(*frame);
    for (const double radius : {0.05, 0.15, 0.4})
      for (const int m : {1, 3, 6})
        for (const bool negative : {false, true}) {
          const Settings settings{radius, m, negative, nullptr};
          const Outcome pcl_outcome = runPcl<pcl::PointXYZI>(unorganized, settings);
          for (const int window : {1, 2, 4}) {
            SCOPED_TRACE("seed " + std::to_string(seed) + ", r = " + std::to_string(radius) +
                         ", m = " + std::to_string(m) + (negative ? ", negative" : "") +
                         ", window " + std::to_string(window));
            expectSameOutcome(runOurs<pcl::PointXYZI>(frame, settings, window), pcl_outcome);
          }
        }
  }
}

// An organized cloud whose image neighbours are not its spatial neighbours: every decision has to
// come from the exhaustive search behind the image window.
TEST(RadiusOutlierFilter, MatchesPclOnOrganizedCloudWithShuffledPixels)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(40 * 30, 2.0f, rng);
  std::shuffle(cloud->begin(), cloud->end(), rng);
  cloud->width = 40;
  cloud->height = 30;
  pcl_terrain_test::corruptPoints(*cloud, 0.1f, rng);
  ASSERT_TRUE(cloud->isOrganized());
  const Settings settings{0.15, 3, false, nullptr};
  const Outcome pcl_outcome = runPcl<pcl::PointXYZI>(pcl_terrain_test::unorganizedCopy(*cloud), settings);
  EXPECT_FALSE(pcl_outcome.kept.empty());
  EXPECT_FALSE(pcl_outcome.removed.empty());
  expectSameOutcome(runOurs<pcl::PointXYZI>(cloud, settings), pcl_outcome);
}

// --- NaN, indices, negative, keep organized, m = 0 -------------------------------------------------

TEST(RadiusOutlierFilter, MatchesPclOnCloudWithNonFinitePoints)
{
  std::mt19937 rng{42};
  for (const float fraction : {0.05f, 0.3f, 0.9f}) {
    SCOPED_TRACE("non-finite fraction " + std::to_string(fraction));
    Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(3000, 3.0f, rng);
    pcl_terrain_test::corruptPoints(*cloud, fraction, rng);
    for (const bool negative : {false, true}) {
      const Settings settings{0.15, 3, negative, nullptr};
      const Outcome ours = runOurs<pcl::PointXYZI>(cloud, settings);
      expectSameOutcome(ours, runPcl<pcl::PointXYZI>(cloud, settings));
      // A non-finite point is never an inlier.
      for (const auto index : negative ? ours.removed : ours.kept)
        EXPECT_TRUE(pcl::isXYZFinite((*cloud)[index])) << "index " << index;
    }
  }
}

TEST(RadiusOutlierFilter, MatchesPclOnIndexSubsets)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(4000, 3.0f, rng);
  pcl_terrain_test::corruptPoints(*cloud, 0.05f, rng);
  pcl::Indices all(cloud->size());
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);

  // A sorted half, an unsorted third (output order follows the indices), and no index at all.
  auto half = pcl::make_shared<pcl::Indices>(all.begin(), all.begin() + all.size() / 2);
  std::sort(half->begin(), half->end());
  auto third = pcl::make_shared<pcl::Indices>(all.begin(), all.begin() + all.size() / 3);
  auto none = pcl::make_shared<pcl::Indices>();
  for (const auto& subset : {half, third, none})
    for (const bool negative : {false, true}) {
      SCOPED_TRACE(std::to_string(subset->size()) + " indices" + (negative ? ", negative" : ""));
      const Settings settings{0.2, 3, negative, subset};
      const Outcome ours = runOurs<pcl::PointXYZI>(cloud, settings);
      expectSameOutcome(ours, runPcl<pcl::PointXYZI>(cloud, settings));
      EXPECT_EQ(ours.kept.size() + ours.removed.size(), subset->size());
    }
  // Points outside the subset still count as neighbours: a point whose only neighbours are left
  // out of the indices is kept.
  Cloud::Ptr pair = pcl::make_shared<Cloud>();
  pair->resize(3);
  (*pair)[0].getVector3fMap() = Eigen::Vector3f(0.0f, 0.0f, 0.0f);
  (*pair)[1].getVector3fMap() = Eigen::Vector3f(0.1f, 0.0f, 0.0f);
  (*pair)[2].getVector3fMap() = Eigen::Vector3f(0.0f, 0.1f, 0.0f);
  auto first = pcl::make_shared<pcl::Indices>(pcl::Indices{0});
  const Settings settings{0.15, 2, false, first};
  const Outcome ours = runOurs<pcl::PointXYZI>(pair, settings);
  EXPECT_EQ(ours.kept, pcl::Indices{0});
  expectSameOutcome(ours, runPcl<pcl::PointXYZI>(pair, settings));
}

TEST(RadiusOutlierFilter, NegativeGivesTheComplement)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(2000, 3.0f, rng);
  pcl_terrain_test::corruptPoints(*cloud, 0.1f, rng);
  const Outcome positive = runOurs<pcl::PointXYZI>(cloud, {0.15, 3, false, nullptr});
  const Outcome negative = runOurs<pcl::PointXYZI>(cloud, {0.15, 3, true, nullptr});
  EXPECT_EQ(positive.kept, negative.removed);
  EXPECT_EQ(positive.removed, negative.kept);
  expectSameOutcome(negative, runPcl<pcl::PointXYZI>(cloud, {0.15, 3, true, nullptr}));
}

TEST(RadiusOutlierFilter, KeepOrganizedMatchesPclPointForPoint)
{
  const Cloud::Ptr frame = organizedFrame(7);
  const Cloud::Ptr unorganized = pcl_terrain_test::unorganizedCopy(*frame);
  for (const bool negative : {false, true}) {
    SCOPED_TRACE(negative ? "negative" : "positive");
    pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> ours;
    ours.setInputCloud(frame);
    ours.setNegative(negative);
    ours.setKeepOrganized(true);
    Cloud ours_cloud;
    ours.filter(ours_cloud);

    pcl::RadiusOutlierRemoval<pcl::PointXYZI> stock;
    stock.setInputCloud(unorganized);
    // Finite points only (see runPcl); the others are NaN in the output anyway.
    auto finite = pcl::make_shared<pcl::Indices>();
    for (std::size_t i = 0; i < unorganized->size(); ++i)
      if (pcl::isXYZFinite((*unorganized)[i]))
        finite->push_back(static_cast<pcl::index_t>(i));
    stock.setIndices(finite);
    stock.setRadiusSearch(0.15);
    stock.setMinNeighborsInRadius(3);
    stock.setNegative(negative);
    stock.setKeepOrganized(true);
    Cloud stock_cloud;
    stock.filter(stock_cloud);

    EXPECT_EQ(ours_cloud.width, frame->width);
    EXPECT_EQ(ours_cloud.height, frame->height);
    ASSERT_EQ(ours_cloud.size(), stock_cloud.size());
    EXPECT_FALSE(ours_cloud.is_dense);
    std::size_t removed = 0;
    for (std::size_t i = 0; i < ours_cloud.size(); ++i) {
      const bool ours_finite = pcl::isXYZFinite(ours_cloud[i]);
      ASSERT_EQ(ours_finite, pcl::isXYZFinite(stock_cloud[i])) << "point " << i;
      if (ours_finite) {
        EXPECT_EQ(ours_cloud[i].getVector3fMap(), stock_cloud[i].getVector3fMap()) << "point " << i;
      }
      else {
        ++removed;
      }
      // Only coordinates are overwritten, as in PCL: the intensity survives.
      EXPECT_EQ(ours_cloud[i].intensity, (*frame)[i].intensity) << "point " << i;
    }
    EXPECT_GT(removed, 0u);
  }
}

TEST(RadiusOutlierFilter, ZeroMinNeighboursKeepsEveryFinitePoint)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(1000, 10.0f, rng);
  pcl_terrain_test::corruptPoints(*cloud, 0.2f, rng);
  const Settings settings{0.01, 0, false, nullptr};
  const Outcome ours = runOurs<pcl::PointXYZI>(cloud, settings);
  std::size_t finite = 0;
  for (const auto& point : *cloud)
    finite += pcl::isXYZFinite(point) ? 1 : 0;
  EXPECT_EQ(ours.kept.size(), finite);
  expectSameOutcome(ours, runPcl<pcl::PointXYZI>(cloud, settings));

  // A dense cloud goes through PCL's other branch; every point is kept.
  Cloud::Ptr dense = pcl_terrain_test::randomClusteredCloud(500, 10.0f, rng);
  const Outcome dense_ours = runOurs<pcl::PointXYZI>(dense, settings);
  EXPECT_EQ(dense_ours.kept.size(), dense->size());
  expectSameOutcome(dense_ours, runPcl<pcl::PointXYZI>(dense, settings));
}

TEST(RadiusOutlierFilter, EmptyCloudGivesEmptyOutput)
{
  auto empty = pcl::make_shared<Cloud>();
  const Outcome ours = runOurs<pcl::PointXYZI>(empty, {});
  EXPECT_TRUE(ours.kept.empty());
  EXPECT_TRUE(ours.removed.empty());
  pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> filter;
  filter.setInputCloud(empty);
  Cloud output;
  filter.filter(output);
  EXPECT_TRUE(output.empty());
}

TEST(RadiusOutlierFilter, PointXYZInstantiationMatchesPcl)
{
  std::mt19937 rng{42};
  auto cloud = pcl_terrain_test::randomClusteredCloud<pcl::PointXYZ>(2000, 3.0f, rng);
  pcl_terrain_test::corruptPoints(*cloud, 0.05f, rng);
  const Settings settings{0.15, 3, false, nullptr};
  expectSameOutcome(runOurs<pcl::PointXYZ>(cloud, settings), runPcl<pcl::PointXYZ>(cloud, settings));
}

// --- the real KITTI scan -------------------------------------------------------------------------

TEST(RadiusOutlierFilter, MatchesPclOnRealKittiScan)
{
  const std::string path = pcl_terrain_test::kittiScanPath();
  // Every 2nd point: about 62 000 points keep PCL's k-d tree runs to a few hundred milliseconds.
  Cloud::Ptr scan = pcl_terrain_test::readKittiScan(path, 2);
  if (!scan)
    GTEST_SKIP() << pcl_terrain_test::missingDataMessage(path);
  ASSERT_GT(scan->size(), 10000u);
  for (const bool dense : {true, false})
    for (const double radius : {0.15, 0.5}) {
      SCOPED_TRACE((dense ? "dense, r = " : "not dense, r = ") + std::to_string(radius));
      scan->is_dense = dense;
      const Settings settings{radius, 3, false, nullptr};
      const Outcome pcl_outcome = runPcl<pcl::PointXYZI>(scan, settings);
      EXPECT_FALSE(pcl_outcome.kept.empty());
      EXPECT_FALSE(pcl_outcome.removed.empty());
      expectSameOutcome(runOurs<pcl::PointXYZI>(scan, settings), pcl_outcome);
    }
}

// --- setter validation -----------------------------------------------------------------------------

// The message of the InvalidParameter a call throws.
template <typename Call>
std::string
invalidParameterMessage(Call call)
{
  return pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>(call);
}

TEST(RadiusOutlierFilter, SettersRejectInvalidValuesNamingThem)
{
  pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> filter;
  const std::string radius = invalidParameterMessage([&] { filter.setRadiusSearch(-1.0); });
  EXPECT_NE(radius.find("radius = -1"), std::string::npos) << radius;
  EXPECT_NE(radius.find("expected > 0"), std::string::npos) << radius;
  EXPECT_NE(radius.find("setRadiusSearch"), std::string::npos) << radius;
  EXPECT_NE(invalidParameterMessage([&] { filter.setRadiusSearch(0.0); }).find("radius = 0"),
            std::string::npos);
  EXPECT_NE(invalidParameterMessage([&] { filter.setRadiusSearch(std::nan("")); }).find("radius = nan"),
            std::string::npos);
  EXPECT_NE(invalidParameterMessage([&] { filter.setRadiusSearch(HUGE_VAL); }).find("radius = inf"),
            std::string::npos);
  const std::string m = invalidParameterMessage([&] { filter.setMinNeighborsInRadius(-1); });
  EXPECT_NE(m.find("min_neighbors = -1"), std::string::npos) << m;
  EXPECT_NE(m.find("expected >= 0"), std::string::npos) << m;
  const std::string window = invalidParameterMessage([&] { filter.setWindowHalfSize(0); });
  EXPECT_NE(window.find("window_half_size = 0"), std::string::npos) << window;

  // The filter keeps its previous, valid values, and the error is a pcl::PCLException too.
  EXPECT_DOUBLE_EQ(filter.getRadiusSearch(), 0.15);
  EXPECT_EQ(filter.getMinNeighborsInRadius(), 3);
  EXPECT_EQ(filter.getWindowHalfSize(), 2);
  EXPECT_THROW(filter.setRadiusSearch(-1.0), pcl::PCLException);
}

TEST(RadiusOutlierFilter, DefaultsAreTheDissertationValues)
{
  const pcl_terrain::RadiusOutlierFilter<pcl::PointXYZI> filter;
  EXPECT_DOUBLE_EQ(filter.getRadiusSearch(), 0.15);
  EXPECT_EQ(filter.getMinNeighborsInRadius(), 3);
}

} // namespace
