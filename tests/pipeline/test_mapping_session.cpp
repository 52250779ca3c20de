// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/pipeline/mapping_session.h>

#include "error_message.h"
#include "hand_grids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using pcl_terrain::MethodConfusions;
using pcl_terrain::no_class;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

/** A map of three 1 m cells under the hand grid's cells (identity pose), each of the given class. */
TerrainMap
mapOfClasses(const std::vector<int>& classes)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  parameters.resolution = 1.0;
  TerrainMap map(parameters, TerrainMap::Position(0.0, -1.5), TerrainMap::Size(1, 3));
  for (int c = 0; c < 3; ++c) {
    const float asphalt = classes[static_cast<std::size_t>(c)] == 0 ? 0.8f : 0.3f;
    map.classProbabilities()(0, c) = asphalt;
    map.classProbabilities()(1, c) = 1.0f - asphalt;
    map.observations()[c] = 1;
  }
  return map;
}

TEST(MethodConfusions, EachMethodIsScoredWithItsOwnLabelOnTheSameCells)
{
  // Grid cells 0, 1, 2 at y = −1, 0, 1; true classes asphalt, grass, grass.
  const pcl_terrain::TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  const std::vector<int> truth{0, 1, 1};
  pcl_terrain::TerrainClassification classification;
  classification.cellwise = {0, 0, 1}; // cell 1 wrong
  classification.spatial = {0, 1, 1};  // all right
  const TerrainMap temporal = mapOfClasses({1, 0, 1});        // cells 0 and 1 wrong
  const TerrainMap spatio_temporal = mapOfClasses({0, 1, 1}); // all right
  MethodConfusions methods(2);
  methods.add(grid, Eigen::Isometry3d::Identity(), truth, classification, temporal, spatio_temporal);
  EXPECT_EQ(methods.frames, 1);
  EXPECT_EQ(methods.cellwise.counts().sum(), 3.0);
  // Mean per-class rates: cell-wise (1/1 + 1/2) / 2, temporal (0/1 + 1/2) / 2.
  EXPECT_DOUBLE_EQ(methods.cellwise.classificationRate(), 0.75);
  EXPECT_DOUBLE_EQ(methods.spatial.classificationRate(), 1.0);
  EXPECT_DOUBLE_EQ(methods.temporal.classificationRate(), 0.25);
  EXPECT_DOUBLE_EQ(methods.spatio_temporal.classificationRate(), 1.0);
}

TEST(MethodConfusions, PerClassRatesAreEachMethodsTruePositiveRatesByClass)
{
  // Two frames of the three cells (true asphalt, grass, grass), each method right on other cells.
  const pcl_terrain::TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  pcl_terrain::TerrainClassification first, second;
  first.cellwise = {0, 0, 1};
  first.spatial = {0, 1, 1};
  second.cellwise = {1, 1, 1};
  second.spatial = {0, 1, 0};
  MethodConfusions methods(2);
  methods.add(grid, Eigen::Isometry3d::Identity(), {0, 1, 1}, first, mapOfClasses({1, 0, 1}), mapOfClasses({0, 1, 1}));
  methods.add(grid, Eigen::Isometry3d::Identity(), {0, 1, 1}, second, mapOfClasses({0, 0, 0}), mapOfClasses({0, 1, 0}));
  // Asphalt: 2 samples, grass: 4. Right on asphalt / grass: cell-wise 1 of 2 / 3 of 4, spatial
  // 2 of 2 / 3 of 4, temporal 1 of 2 / 1 of 4, spatio-temporal 2 of 2 / 3 of 4.
  const Eigen::Matrix<double, 4, Eigen::Dynamic> rates = methods.perClassRates();
  ASSERT_EQ(rates.cols(), 2);
  const double expected[4][2] = {{0.5, 0.75}, {1.0, 0.75}, {0.5, 0.25}, {1.0, 0.75}};
  for (int m = 0; m < 4; ++m)
    for (int k = 0; k < 2; ++k)
      EXPECT_DOUBLE_EQ(rates(m, k), expected[m][k]) << MethodConfusions::method_names[static_cast<std::size_t>(m)] << ", class " << k;
  // Their mean is the rate of Tab. 6.1.
  EXPECT_DOUBLE_EQ(rates.row(2).mean(), methods.temporal.classificationRate());
}

TEST(MethodConfusions, PerClassRateOfAClassWithoutSamplesIsNaN)
{
  const pcl_terrain::TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  pcl_terrain::TerrainClassification classification;
  classification.cellwise = {1, 1, 1};
  MethodConfusions methods(2);
  const TerrainMap grass = mapOfClasses({1, 1, 1});
  methods.add(grid, Eigen::Isometry3d::Identity(), {1, 1, 1}, classification, grass, grass);
  const Eigen::Matrix<double, 4, Eigen::Dynamic> rates = methods.perClassRates();
  for (int m = 0; m < 4; ++m) {
    EXPECT_TRUE(std::isnan(rates(m, 0))) << m;
    EXPECT_DOUBLE_EQ(rates(m, 1), 1.0) << m;
  }
}

TEST(MethodConfusions, CellsWithoutTruthLabelOrMapDataAreSkippedByAllFour)
{
  const pcl_terrain::TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  pcl_terrain::TerrainClassification classification;
  classification.cellwise = {0, no_class, 1}; // cell 1 unclassified (an obstacle)
  TerrainMap temporal = mapOfClasses({0, 0, 1});
  temporal.observations()[2] = 0; // the map cell under cell 2 has no data
  MethodConfusions methods(2);
  // Without spatial labels the spatial method is the cell-wise one.
  methods.add(grid, Eigen::Isometry3d::Identity(), {0, 1, 1}, classification, temporal, mapOfClasses({0, 0, 0}));
  EXPECT_EQ(methods.cellwise.counts().sum(), 1.0);
  EXPECT_EQ(methods.spatial.counts().sum(), 1.0);
  EXPECT_EQ(methods.temporal.counts().sum(), 1.0);
  EXPECT_EQ(methods.spatio_temporal.counts().sum(), 1.0);
  // Shifted 3 m along y, every centre leaves the maps: nothing is scored.
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation().y() = 3.0;
  MethodConfusions shifted(2);
  shifted.add(grid, away, {0, 1, 1}, classification, temporal, temporal);
  EXPECT_EQ(shifted.cellwise.counts().sum(), 0.0);
}

TEST(MethodConfusions, LabelListsOfAnotherSizeThrow)
{
  const pcl_terrain::TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  pcl_terrain::TerrainClassification classification;
  classification.cellwise = {0, 0};
  MethodConfusions methods(2);
  const TerrainMap map = mapOfClasses({0, 0, 0});
  const std::string message = errorMessage<pcl_terrain::InvalidInput>(
      [&] { methods.add(grid, Eigen::Isometry3d::Identity(), {0, 1, 1}, classification, map, map); });
  EXPECT_NE(message.find("3 true, 2 cell-wise and 2 spatial labels for a grid of 3 cells; expected one per cell"), std::string::npos)
      << message;
}

} // namespace
