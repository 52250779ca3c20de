// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/features/lidar_context_features.h>
#include <pcl_terrain/features/lidar_feature_set.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using pcl_terrain::FeatureMatrix;
using pcl_terrain::LidarCellFeatures;
using pcl_terrain::TerrainGrid;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

/** Grid (default geometry: x ∈ [0, 8), y ∈ [−4, 4), 20 cm, identity ground transform), cell
 * features and context of a cloud. */
struct Context {
  TerrainGrid grid;
  LidarCellFeatures features;
  FeatureMatrix context;

  explicit Context(const Cloud::ConstPtr& cloud, bool normalize = false,
                   const Eigen::Isometry3f& ground_T_sensor = Eigen::Isometry3f::Identity())
  {
    pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
    builder.setInputCloud(cloud);
    builder.setGroundTransform(ground_T_sensor);
    builder.compute(grid);
    pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI> extractor;
    extractor.setIntensityNormalization(normalize);
    extractor.setInputCloud(cloud);
    extractor.setTerrainGrid(grid);
    extractor.compute(features);
    pcl_terrain::LidarContextExtractor().compute(grid, features, context);
  }

  /** The value of the named context column at grid cell (row, col). */
  float
  at(int row, int col, const std::string& name) const
  {
    const int cell = row * grid.cols() + col;
    const auto it = std::find(features.cells.begin(), features.cells.end(), cell);
    EXPECT_NE(it, features.cells.end()) << "cell " << row << "," << col << " is empty";
    const auto column = std::find_if(pcl_terrain::lidar_context_feature_names.begin(),
                                     pcl_terrain::lidar_context_feature_names.end(),
                                     [&](const char* n) { return name == n; });
    EXPECT_NE(column, pcl_terrain::lidar_context_feature_names.end()) << name;
    return context(it - features.cells.begin(), column - pcl_terrain::lidar_context_feature_names.begin());
  }
};

/** Three points at height z and intensity i in the middle of grid cell (row, col) (20 cm cells
 * from x = 0, y = −4). */
void
addCell(Cloud& cloud, int row, int col, float z, float intensity)
{
  const float x = 0.2f * static_cast<float>(row) + 0.1f, y = -4.0f + 0.2f * static_cast<float>(col) + 0.1f;
  for (const float dy : {-0.05f, 0.0f, 0.05f})
    cloud.push_back(makePoint(x, y + dy, z, intensity));
}

/** A road (row 10, height 0, intensity 10) below a kerb of 0.12 m to a sidewalk (row 11,
 * intensity 30), columns 20–22; one more road cell at column 23 (intensity 14) and a lone cell far
 * away. */
Cloud::Ptr
kerbCloud()
{
  auto cloud = pcl::make_shared<Cloud>();
  for (const int col : {20, 21, 22}) {
    addCell(*cloud, 10, col, 0.0f, 10.0f);
    addCell(*cloud, 11, col, 0.12f, 30.0f);
  }
  addCell(*cloud, 10, 23, 0.0f, 14.0f);
  addCell(*cloud, 30, 5, 0.05f, 20.0f);
  return cloud;
}

TEST(LidarContextExtractor, KerbStepShowsInTheStepColumnsOfBothSides)
{
  const Context kerb(kerbCloud());
  ASSERT_EQ(kerb.context.cols(), pcl_terrain::lidar_context_feature_count);
  ASSERT_EQ(kerb.context.rows(), static_cast<Eigen::Index>(kerb.features.cells.size()));
  // Road cell (10, 21): the sidewalk is one row ahead.
  EXPECT_NEAR(kerb.at(10, 21, "step_front"), 0.12f, 1e-6f);
  EXPECT_EQ(kerb.at(10, 21, "step_back"), 0.0f); // row 9 is empty
  EXPECT_NEAR(kerb.at(10, 21, "step_left"), 0.0f, 1e-6f);
  EXPECT_NEAR(kerb.at(10, 21, "step_right"), 0.0f, 1e-6f);
  EXPECT_NEAR(kerb.at(10, 21, "step_max"), 0.12f, 1e-6f);
  EXPECT_NEAR(kerb.at(10, 21, "step_min"), 0.0f, 1e-6f);
  // Sidewalk cell (11, 21): the road is one row behind, 0.12 m down.
  EXPECT_NEAR(kerb.at(11, 21, "step_back"), -0.12f, 1e-6f);
  EXPECT_EQ(kerb.at(11, 21, "step_front"), 0.0f);
  EXPECT_NEAR(kerb.at(11, 21, "step_min"), -0.12f, 1e-6f);
  EXPECT_NEAR(kerb.at(11, 21, "step_max"), 0.0f, 1e-6f);
}

TEST(LidarContextExtractor, RingStatisticsAreThoseOfTheNonEmptyNeighbours)
{
  const Context kerb(kerbCloud());
  // Ring 1 of (10, 21): road (10, 20), (10, 22) at 0 m, intensity 10; sidewalk (11, 20–22) at
  // 0.12 m, intensity 30. Heights {0, 0, .12, .12, .12}: mean .072, deviation √.003456.
  EXPECT_EQ(kerb.at(10, 21, "ring1_count"), 5.0f);
  EXPECT_NEAR(kerb.at(10, 21, "ring1_dh_mean"), 0.072f, 1e-6f);
  EXPECT_NEAR(kerb.at(10, 21, "ring1_h_sigma"), std::sqrt(0.003456f), 1e-6f);
  EXPECT_NEAR(kerb.at(10, 21, "ring1_i_mean"), 22.0f, 1e-5f);
  EXPECT_NEAR(kerb.at(10, 21, "ring1_i_sigma"), std::sqrt(96.0f), 1e-4f);
  // Ring 2 of (10, 21) holds (10, 23) only.
  EXPECT_EQ(kerb.at(10, 21, "ring2_count"), 1.0f);
  EXPECT_NEAR(kerb.at(10, 21, "ring2_dh_mean"), 0.0f, 1e-6f);
  EXPECT_EQ(kerb.at(10, 21, "ring2_h_sigma"), 0.0f);
  EXPECT_NEAR(kerb.at(10, 21, "ring2_i_mean"), 14.0f, 1e-5f);
  EXPECT_EQ(kerb.at(10, 21, "ring2_i_sigma"), 0.0f);
}

TEST(LidarContextExtractor, MissingNeighboursGetTheDocumentedFillValues)
{
  const Context kerb(kerbCloud());
  // The lone cell (30, 5): no neighbour at all.
  for (const char* step : {"step_front", "step_back", "step_left", "step_right", "step_max", "step_min"})
    EXPECT_EQ(kerb.at(30, 5, step), 0.0f) << step;
  for (const std::string ring : {"ring1_", "ring2_"}) {
    EXPECT_EQ(kerb.at(30, 5, ring + "count"), 0.0f);
    EXPECT_EQ(kerb.at(30, 5, ring + "dh_mean"), 0.0f);
    EXPECT_EQ(kerb.at(30, 5, ring + "h_sigma"), 0.0f);
    EXPECT_EQ(kerb.at(30, 5, ring + "i_mean"), 20.0f); // the cell's own I_mean
    EXPECT_EQ(kerb.at(30, 5, ring + "i_sigma"), 0.0f);
  }
  EXPECT_TRUE(kerb.context.allFinite());
  // A cell on the grid's edge: its neighbours outside the grid are missing, not read.
  auto edge = pcl::make_shared<Cloud>();
  addCell(*edge, 0, 0, 0.0f, 5.0f);
  addCell(*edge, 1, 0, 0.1f, 5.0f);
  const Context corner(edge);
  EXPECT_NEAR(corner.at(0, 0, "step_front"), 0.1f, 1e-6f);
  EXPECT_EQ(corner.at(0, 0, "step_back"), 0.0f);
  EXPECT_EQ(corner.at(0, 0, "step_right"), 0.0f);
  EXPECT_EQ(corner.at(0, 0, "ring1_count"), 1.0f);
}

TEST(LidarContextExtractor, FeaturesOfAnotherGridAreInvalidInput)
{
  const Context kerb(kerbCloud());
  auto small = pcl::make_shared<Cloud>();
  addCell(*small, 0, 0, 0.0f, 5.0f);
  const Context other(small);
  FeatureMatrix context;
  const std::string message = errorMessage<pcl_terrain::InvalidInput>(
      [&] { pcl_terrain::LidarContextExtractor().compute(other.grid, kerb.features, context); });
  EXPECT_NE(message.find("feature row 0 is of cell " + std::to_string(kerb.features.cells[0]) +
                         "; expected a non-empty cell of the 1600-cell grid"),
            std::string::npos)
      << message;
  const std::string wide = errorMessage<pcl_terrain::InvalidInput>(
      [&] { pcl_terrain::LidarContextExtractor().computeWide(other.grid, kerb.features, context); });
  EXPECT_NE(wide.find("[pcl_terrain::LidarContextExtractor::computeWide] feature row 0 is of cell " +
                      std::to_string(kerb.features.cells[0]) + "; expected a non-empty cell of the 1600-cell grid"),
            std::string::npos)
      << wide;
}

/** The wide-window columns of a Context, by name, at grid cell (row, col). */
float
wideAt(const Context& context, const FeatureMatrix& wide, int row, int col, const std::string& name)
{
  const auto it = std::find(context.features.cells.begin(), context.features.cells.end(), row * context.grid.cols() + col);
  const auto& names = pcl_terrain::lidar_wide_context_feature_names;
  const auto column = std::find_if(names.begin(), names.end(), [&](const char* n) { return name == n; });
  EXPECT_NE(column, names.end()) << name;
  return wide(it - context.features.cells.begin(), column - names.begin());
}

TEST(LidarContextExtractor, WideWindowComparesTheCellWithItsLocalGround)
{
  // kerbCloud plus a car-high cell (1 m, an obstacle) at (13, 21), inside the 11 × 11 window
  // (1 m / 20 cm = 5 cells) of the road cell (10, 21).
  auto cloud = kerbCloud();
  addCell(*cloud, 13, 21, 1.0f, 50.0f);
  const Context kerb(cloud);
  FeatureMatrix wide;
  pcl_terrain::LidarContextExtractor().computeWide(kerb.grid, kerb.features, wide);
  ASSERT_EQ(wide.rows(), static_cast<Eigen::Index>(kerb.features.cells.size()));
  ASSERT_EQ(wide.cols(), pcl_terrain::lidar_wide_context_feature_count);
  // Road (10, 21): window cells (10, 20), (10, 22), (10, 23), (11, 20–22) and the obstacle, of 120.
  // Ground heights {0, 0, 0, .12, .12, .12}: median (element 2) 0, lower quartile (element 1) 0;
  // intensities {10, 10, 14, 30, 30, 30}: median 14, own 10.
  EXPECT_FLOAT_EQ(wideAt(kerb, wide, 10, 21, "wide_fill"), 7.0f / 120.0f);
  EXPECT_FLOAT_EQ(wideAt(kerb, wide, 10, 21, "wide_obstacle_fraction"), 1.0f / 7.0f);
  EXPECT_NEAR(wideAt(kerb, wide, 10, 21, "wide_dh_median"), 0.0f, 1e-6f);
  EXPECT_NEAR(wideAt(kerb, wide, 10, 21, "wide_dh_low"), 0.0f, 1e-6f);
  EXPECT_NEAR(wideAt(kerb, wide, 10, 21, "wide_di_median"), -4.0f, 1e-5f);
  // Sidewalk (11, 21): ground heights {0, 0, 0, 0, .12, .12} → median 0: it sits 0.12 m above its
  // surroundings; intensities {10, 10, 10, 14, 30, 30} → median 10, own 30.
  EXPECT_NEAR(wideAt(kerb, wide, 11, 21, "wide_dh_median"), 0.12f, 1e-6f);
  EXPECT_NEAR(wideAt(kerb, wide, 11, 21, "wide_dh_low"), 0.12f, 1e-6f);
  EXPECT_NEAR(wideAt(kerb, wide, 11, 21, "wide_di_median"), 20.0f, 1e-5f);
  // The lone cell (30, 5): an empty window gives zeros.
  for (const char* name : pcl_terrain::lidar_wide_context_feature_names)
    EXPECT_EQ(wideAt(kerb, wide, 30, 5, name), 0.0f) << name;
}

TEST(NormalizedIntensity, DividesOutInverseSquareRangeAndIncidence)
{
  // I · r² / cos θ, with cos θ clamped at 0.1 for grazing returns.
  EXPECT_FLOAT_EQ(pcl_terrain::normalizedIntensity(0.5f, 2.0f, 0.5f), 4.0f);
  EXPECT_FLOAT_EQ(pcl_terrain::normalizedIntensity(1.0f, 2.0f, 0.05f), 40.0f);
  EXPECT_FLOAT_EQ(pcl_terrain::normalizedIntensity(1.0f, 3.0f, 1.0f), 9.0f);
}

TEST(LidarFeatureExtractor, NormalizesASyntheticReturnOfKnownRangeAndAngle)
{
  // The sensor 1 m above the ground; a ground point 2 m ahead: range √5, cos θ = 1/√5 against
  // the ground normal, so I' = I · 5 · √5.
  Eigen::Isometry3f ground_T_sensor = Eigen::Isometry3f::Identity();
  ground_T_sensor.translation() = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(2.0f, 0.0f, -1.0f, 0.4f));
  const Context raw(cloud, false, ground_T_sensor);
  const Context normalized(cloud, true, ground_T_sensor);
  constexpr int i_mean_column = pcl_terrain::lidarFeatureColumn("i_mean");
  EXPECT_FLOAT_EQ(raw.features.values(0, i_mean_column), 0.4f);
  EXPECT_NEAR(normalized.features.values(0, i_mean_column), 0.4f * 5.0f * std::sqrt(5.0f), 1e-5f);
  // Height, distance and angle features do not change.
  for (const char* name : {"h_max", "distance", "incidence_angle", "n_points"})
    EXPECT_EQ(raw.features.values(0, pcl_terrain::lidarFeatureColumn(name)),
              normalized.features.values(0, pcl_terrain::lidarFeatureColumn(name)))
        << name;
}

TEST(LidarFeatureSet, NamesRoundTripAndColumnsStartWithEquation44)
{
  for (const char* name : pcl_terrain::lidar_feature_set_names) {
    EXPECT_TRUE(pcl_terrain::isLidarFeatureSet(name));
    EXPECT_EQ(pcl_terrain::lidarFeatureSetName(pcl_terrain::lidarFeatureSetFromName(name, "test")), name);
  }
  EXPECT_EQ(pcl_terrain::lidarFeatureSetName({}), pcl_terrain::lidar_feature_set);
  EXPECT_EQ(pcl_terrain::lidarFeatureSetName({true, true}), "lidar_context_normalized");
  EXPECT_TRUE(pcl_terrain::isLidarFeatureSet(pcl_terrain::recommended_lidar_feature_set));
  const auto context = pcl_terrain::lidarFeatureSetColumns({false, true});
  ASSERT_EQ(context.size(), 27u);
  for (int i = 0; i < pcl_terrain::lidar_feature_count; ++i)
    EXPECT_EQ(context[static_cast<std::size_t>(i)], pcl_terrain::lidar_feature_names[static_cast<std::size_t>(i)]);
  EXPECT_EQ(context.back(), "ring2_i_sigma");
  EXPECT_EQ(pcl_terrain::lidarFeatureSetColumns({true, false}).size(), 11u);
  // The wide set: the context set's 27 columns unchanged, then the 5 of the wide window.
  EXPECT_EQ(pcl_terrain::lidarFeatureSetName({false, true, true}), "lidar_context_wide");
  EXPECT_EQ(pcl_terrain::lidarFeatureSetFromName("lidar_context_wide", "test"), (pcl_terrain::LidarFeatureSet{false, true, true}));
  const auto wide = pcl_terrain::lidarFeatureSetColumns({false, true, true});
  ASSERT_EQ(wide.size(), 32u);
  EXPECT_TRUE(std::equal(context.begin(), context.end(), wide.begin()));
  EXPECT_EQ(wide.back(), "wide_di_median");
}

TEST(LidarFeatureSet, AnotherSetNameIsInvalidInputNamingTheSource)
{
  EXPECT_FALSE(pcl_terrain::isLidarFeatureSet("ltp k=9"));
  const std::string message =
      errorMessage<pcl_terrain::InvalidInput>([] { pcl_terrain::lidarFeatureSetFromName("ltp k=9", "road.forest"); });
  EXPECT_NE(message.find("road.forest: feature set 'ltp k=9' is not a LiDAR feature set; expected lidar, "
                         "lidar_normalized, lidar_context, lidar_context_normalized or lidar_context_wide"),
            std::string::npos)
      << message;
}

} // namespace
