// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/segmentation/ground_plane.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using Extractor = pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI>;
using pcl_terrain::LidarCellFeatures;
using pcl_terrain::TerrainGrid;
using pcl_terrain_test::makePoint;

constexpr float deg = 3.14159265358979f / 180.0f;

// Column indices of Eq. 4.4.
enum Feature { h_max, h_sigma, i_min, i_max, i_range, i_mean, i_median, i_sigma, distance, incidence, n_points };

struct Computed {
  TerrainGrid grid;
  LidarCellFeatures features;
};

// Builds the grid (default geometry: x ∈ [0, 8), y ∈ [−4, 4), 20 cm) and its features.
Computed
compute(const Cloud::ConstPtr& cloud, const Eigen::Isometry3f& ground_T_sensor = Eigen::Isometry3f::Identity())
{
  Computed out;
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setInputCloud(cloud);
  builder.setGroundTransform(ground_T_sensor);
  builder.compute(out.grid);
  Extractor extractor;
  extractor.setInputCloud(cloud);
  extractor.setTerrainGrid(out.grid);
  extractor.compute(out.features);
  return out;
}

// The feature row of the cell containing ground position (x, y).
Eigen::Matrix<float, 1, pcl_terrain::lidar_feature_count>
rowOf(const Computed& computed, float x, float y)
{
  const int cell = computed.grid.cellAt(x, y);
  const auto it = std::find(computed.features.cells.begin(), computed.features.cells.end(), cell);
  EXPECT_NE(it, computed.features.cells.end()) << "cell " << cell << " has no features";
  return computed.features.values.row(it - computed.features.cells.begin());
}

// Compares a feature row with the hand-computed values, naming the feature that differs.
void
expectFeatures(const Eigen::Matrix<float, 1, pcl_terrain::lidar_feature_count>& actual,
               const std::array<float, pcl_terrain::lidar_feature_count>& expected)
{
  for (int i = 0; i < pcl_terrain::lidar_feature_count; ++i)
    EXPECT_NEAR(actual[i], expected[i], 1e-5f) << pcl_terrain::lidar_feature_names[i];
}

TEST(LidarFeatureExtractor, FeatureNamesFollowEquation44)
{
  const std::array<std::string, 11> expected{"h_max", "h_sigma", "i_min", "i_max", "i_range", "i_mean",
                                             "i_median", "i_sigma", "distance", "incidence_angle", "n_points"};
  for (int i = 0; i < pcl_terrain::lidar_feature_count; ++i)
    EXPECT_EQ(pcl_terrain::lidar_feature_names[i], expected[i]);
}

TEST(LidarFeatureExtractor, ThreePointCellMatchesHandComputation)
{
  // The cloud is in the ground frame (identity transform), cell x ∈ [1.0, 1.2), y ∈ [0, 0.2).
  // heights     0.02, 0.05, 0.11   intensities 0.20, 0.50, 0.35
  // h_max = 0.11; mean h = 0.06, deviations −0.04, −0.01, 0.05, squares sum 0.0042,
  //   h_σ = √(0.0042 / 3) = √0.0014 = 0.0374166
  // I_min = 0.20, I_max = 0.50, I_r = 0.30, I_μ = 1.05 / 3 = 0.35, I_m = 0.35 (middle of 3),
  //   deviations −0.15, 0.15, 0: I_σ = √(0.045 / 3) = √0.015 = 0.1224745
  // d: centre (1.1, 0.1, 0), origin (0, 0, 0): √(1.21 + 0.01) = 1.1045361; α = asin(0 / d) = 0
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(1.03f, 0.04f, 0.02f, 0.20f));
  cloud->push_back(makePoint(1.11f, 0.17f, 0.05f, 0.50f));
  cloud->push_back(makePoint(1.19f, 0.09f, 0.11f, 0.35f));
  const Computed computed = compute(cloud);
  ASSERT_EQ(computed.features.cells.size(), 1u);
  expectFeatures(rowOf(computed, 1.1f, 0.1f),
                 {0.11f, 0.0374166f, 0.20f, 0.50f, 0.30f, 0.35f, 0.35f, 0.1224745f, 1.1045361f, 0.0f, 3.0f});
}

TEST(LidarFeatureExtractor, FourPointCellTakesTheMeanOfTheMiddleIntensitiesAsMedian)
{
  // heights −0.01, 0.03, 0.03, 0.07 (mean 0.03; squares of deviations 0.0016, 0, 0, 0.0016):
  //   h_max = 0.07, h_σ = √(0.0032 / 4) = √0.0008 = 0.0282843
  // intensities 0.9, 0.1, 0.4, 0.3 → sorted 0.1, 0.3, 0.4, 0.9: I_m = (0.3 + 0.4) / 2 = 0.35,
  //   I_μ = 1.7 / 4 = 0.425, deviations −0.325, −0.125, −0.025, 0.475, squares sum 0.3475,
  //   I_σ = √(0.3475 / 4) = √0.086875 = 0.2947457, I_r = 0.8
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(2.21f, -1.19f, -0.01f, 0.9f));
  cloud->push_back(makePoint(2.25f, -1.05f, 0.03f, 0.1f));
  cloud->push_back(makePoint(2.32f, -1.11f, 0.03f, 0.4f));
  cloud->push_back(makePoint(2.39f, -1.01f, 0.07f, 0.3f));
  // d: centre (2.3, −1.1, 0), origin (0, 0, 0): √(5.29 + 1.21) = √6.5 = 2.5495098; α = 0
  expectFeatures(rowOf(compute(cloud), 2.3f, -1.1f),
                 {0.07f, 0.0282843f, 0.1f, 0.9f, 0.8f, 0.425f, 0.35f, 0.2947457f, 2.5495098f, 0.0f, 4.0f});
}

TEST(LidarFeatureExtractor, OnePointCellHasZeroDeviationsAndRange)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(0.5f, 0.5f, 0.04f, 0.6f));
  // Centre (0.5, 0.5, 0): d = √0.5 = 0.7071068.
  const auto f = rowOf(compute(cloud), 0.5f, 0.5f);
  expectFeatures(f, {0.04f, 0.0f, 0.6f, 0.6f, 0.0f, 0.6f, 0.6f, 0.0f, 0.7071068f, 0.0f, 1.0f});
  EXPECT_EQ(f[h_sigma], 0.0f); // exactly, not by rounding
  EXPECT_EQ(f[i_sigma], 0.0f);
  EXPECT_EQ(f[i_range], 0.0f);
}

TEST(LidarFeatureExtractor, DistanceAndIncidenceOfACellBelowASensorAtKnownHeight)
{
  // A sensor h above the ground, level or pitched: the cell centre (x, y, 0) is
  // d = √(x² + y² + h²) from the laser origin, seen under α = asin(h / d) from the ground.
  for (const float pitch : {0.0f, 25.0f * deg}) {
    const float h = 0.5f;
    const Eigen::Isometry3f ground_T_sensor = pcl_terrain::GroundPlane::fromMounting(h, pitch, 0.0f).groundFromSensor();
    const Eigen::Isometry3f sensor_T_ground = ground_T_sensor.inverse();
    auto cloud = pcl::make_shared<Cloud>();
    struct Cell {
      float x, y;
    };
    const Cell cells[] = {{1.1f, 0.1f}, {0.1f, -0.1f}, {5.3f, 2.7f}, {7.9f, -3.9f}};
    for (const auto& c : cells) {
      pcl::PointXYZI p = makePoint(0.0f, 0.0f, 0.0f, 0.4f);
      p.getVector3fMap() = sensor_T_ground * Eigen::Vector3f(c.x + 0.03f, c.y - 0.02f, 0.01f);
      cloud->push_back(p);
    }
    const Computed computed = compute(cloud, ground_T_sensor);
    for (const auto& c : cells) {
      SCOPED_TRACE("pitch " + std::to_string(pitch / deg) + "°, cell at " + std::to_string(c.x) + ", " +
                   std::to_string(c.y));
      const float d = std::sqrt(c.x * c.x + c.y * c.y + h * h);
      const auto f = rowOf(computed, c.x, c.y);
      EXPECT_NEAR(f[distance], d, 1e-5f);
      EXPECT_NEAR(f[incidence], std::asin(h / d), 1e-5f);
      EXPECT_NEAR(f[h_max], 0.01f, 1e-5f);
    }
  }
}

// Brute force: every feature of every non-empty cell from its definition, two-pass deviations and
// a sorted median.
TEST(LidarFeatureExtractor, EveryCellOfASimulatedFrameMatchesTheDefinitions)
{
  pcl_terrain::simulation::AngularScanOptions options;
  options.invalid_fraction = 0.0f;
  const auto frame = pcl_terrain::simulation::scanScene(pcl_terrain::simulation::SyntheticScene::campusPatch(), options);
  auto cloud = pcl::make_shared<Cloud>(frame.cloud);
  const Computed computed = compute(cloud, frame.ground_T_sensor);
  const TerrainGrid& grid = computed.grid;
  const Eigen::Vector3f origin = frame.ground_T_sensor.translation();

  std::vector<int> non_empty;
  for (int cell = 0; cell < grid.size(); ++cell)
    if (grid.pointCount(cell) > 0)
      non_empty.push_back(cell);
  ASSERT_EQ(computed.features.cells, non_empty);
  ASSERT_EQ(computed.features.values.rows(), static_cast<Eigen::Index>(non_empty.size()));
  ASSERT_GT(non_empty.size(), 100u);

  for (std::size_t row = 0; row < non_empty.size(); ++row) {
    const int cell = non_empty[row];
    std::vector<double> heights, intensities;
    for (const auto index : grid.pointIndices(cell)) {
      const Eigen::Vector3f g = frame.ground_T_sensor * (*cloud)[index].getVector3fMap();
      heights.push_back(g.z());
      intensities.push_back((*cloud)[index].intensity);
    }
    const auto mean = [](const std::vector<double>& v) {
      double sum = 0.0;
      for (const double x : v)
        sum += x;
      return sum / static_cast<double>(v.size());
    };
    const auto deviation = [&](const std::vector<double>& v) {
      const double m = mean(v);
      double squares = 0.0;
      for (const double x : v)
        squares += (x - m) * (x - m);
      return std::sqrt(squares / static_cast<double>(v.size()));
    };
    std::vector<double> sorted = intensities;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    const Eigen::Vector3f centre = grid.cellCentre(cell);
    const double d = (origin - centre).norm();

    const auto f = computed.features.values.row(static_cast<Eigen::Index>(row));
    SCOPED_TRACE("cell " + std::to_string(cell) + " with " + std::to_string(n) + " points");
    EXPECT_NEAR(f[h_max], *std::max_element(heights.begin(), heights.end()), 1e-5);
    EXPECT_NEAR(f[h_sigma], deviation(heights), 1e-5);
    EXPECT_NEAR(f[i_min], sorted.front(), 1e-6);
    EXPECT_NEAR(f[i_max], sorted.back(), 1e-6);
    EXPECT_NEAR(f[i_range], sorted.back() - sorted.front(), 1e-6);
    EXPECT_NEAR(f[i_mean], mean(intensities), 1e-6);
    EXPECT_NEAR(f[i_median], median, 1e-6);
    EXPECT_NEAR(f[i_sigma], deviation(intensities), 1e-5);
    EXPECT_NEAR(f[distance], d, 1e-5);
    EXPECT_NEAR(f[incidence], std::asin(origin.z() / d), 1e-5);
    EXPECT_EQ(f[n_points], static_cast<float>(n));
  }
}

TEST(LidarFeatureExtractor, EmptyGridGivesNoRows)
{
  const Computed computed = compute(pcl::make_shared<Cloud>());
  EXPECT_TRUE(computed.features.cells.empty());
  EXPECT_EQ(computed.features.values.rows(), 0);
}

TEST(LidarFeatureExtractor, OutputIsFullyOverwritten)
{
  std::mt19937 rng{42};
  auto many = pcl_terrain_test::randomClusteredCloud(4000, 8.0f, rng);
  auto few = pcl::make_shared<Cloud>();
  few->push_back(makePoint(1.0f, 1.0f, 0.0f, 0.3f));
  LidarCellFeatures features = compute(many).features;
  ASSERT_GT(features.cells.size(), 10u);
  const Computed small = compute(few);
  Extractor extractor;
  extractor.setInputCloud(few);
  extractor.setTerrainGrid(small.grid);
  extractor.compute(features);
  EXPECT_EQ(features.cells, small.features.cells);
  EXPECT_EQ(features.values, small.features.values);
}

TEST(LidarFeatureExtractor, GridOfAnotherCloudIsInvalidInput)
{
  std::mt19937 rng{42};
  auto cloud = pcl_terrain_test::randomClusteredCloud(500, 6.0f, rng);
  const Computed computed = compute(cloud);
  EXPECT_EQ(computed.grid.sourceCloudSize(), 500u);
  // A smaller cloud (indices out of range) and a larger one (indices in range, wrong points).
  for (const std::size_t size : {100u, 800u}) {
    auto other = pcl_terrain_test::randomClusteredCloud(size, 6.0f, rng);
    Extractor extractor;
    extractor.setInputCloud(other);
    extractor.setTerrainGrid(computed.grid);
    LidarCellFeatures features;
    const std::string message =
        pcl_terrain_test::errorMessage<pcl_terrain::InvalidInput>([&] { extractor.compute(features); });
    EXPECT_NE(message.find("built from a cloud of 500 points, the input cloud has " + std::to_string(size)),
              std::string::npos)
        << message;
  }
}

TEST(LidarFeatureExtractor, MissingInputOrGridIsInvalidParameter)
{
  LidarCellFeatures features;
  Extractor no_cloud;
  TerrainGrid grid;
  no_cloud.setTerrainGrid(grid);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { no_cloud.compute(features); })
                .find("no input cloud set"),
            std::string::npos);
  Extractor no_grid;
  no_grid.setInputCloud(pcl::make_shared<Cloud>());
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] { no_grid.compute(features); })
                .find("no terrain grid set"),
            std::string::npos);
}

} // namespace
