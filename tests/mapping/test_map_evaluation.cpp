// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/mapping/map_evaluation.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using pcl_terrain::no_class;
using pcl_terrain::PointLabelTruth;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;
constexpr auto npos = std::string::npos;

TerrainMap
twoByTwoMap()
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  parameters.resolution = 1.0;
  // Cells (0,0) (1,0) (0,1) (1,1) cover [0,2) × [0,2); linear index = iy · 2 + ix.
  return TerrainMap(parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(2, 2));
}

TEST(PointLabelTruth, MajorityPerCellWithTiesToTheLowerClass)
{
  PointLabelTruth truth(3, 0.5, TerrainMap::Position(10.0, 20.0));
  Eigen::Matrix2Xd points(2, 6);
  // Cell [10, 10.5) × [20, 20.5): classes 2, 2, 1 → 2. Cell [10.5, 11) × [20, 20.5): 1, 0 → tie → 0.
  points << 10.1, 10.2, 10.4, 10.6, 10.9, 10.3, //
      20.1, 20.4, 20.2, 20.1, 20.3, 20.3;
  truth.add(points, {2, 2, 1, 1, 0, no_class});
  EXPECT_EQ(truth.classAt({10.25, 20.25}), 2);
  EXPECT_EQ(truth.classAt({10.75, 20.25}), 0);
  EXPECT_EQ(truth.classAt({10.25, 20.75}), no_class);
  EXPECT_EQ(truth.cellCount(), 2u);
  // Below and left of the anchor the cells go on (a map grown towards −x, −y).
  Eigen::Matrix2Xd below(2, 2);
  below << 9.9, std::nan(""), 19.9, 0.0;
  truth.add(below, {1, 1});
  EXPECT_EQ(truth.classAt({9.75, 19.75}), 1);
  EXPECT_EQ(truth.cellCount(), 3u); // the NaN point is skipped
}

TEST(PointLabelTruth, CellsOnEitherSideOfTheAnchorAreDistinct)
{
  // Cell indices -1 and 0 on each axis: negative indices pack into keys of their own (found by
  // UBSan: the packing shifted a negative index).
  PointLabelTruth truth(4, 1.0, TerrainMap::Position(0.0, 0.0));
  Eigen::Matrix2Xd points(2, 4);
  points << -0.5, 0.5, -0.5, 0.5, //
      -0.5, -0.5, 0.5, 0.5;
  truth.add(points, {0, 1, 2, 3});
  EXPECT_EQ(truth.cellCount(), 4u);
  EXPECT_EQ(truth.classAt({-0.1, -0.9}), 0);
  EXPECT_EQ(truth.classAt({0.9, -0.1}), 1);
  EXPECT_EQ(truth.classAt({-0.9, 0.1}), 2);
  EXPECT_EQ(truth.classAt({0.1, 0.9}), 3);
  EXPECT_EQ(truth.classAt({-1.5, -0.5}), no_class);
}

TEST(PointLabelTruth, BadInputsThrowWithTheValue)
{
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([] { PointLabelTruth(0, 0.2, {0.0, 0.0}); }).find("classes = 0"), npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([] { PointLabelTruth(2, -1.0, {0.0, 0.0}); }).find("resolution = -1"), npos);
  PointLabelTruth truth(2, 0.2, {0.0, 0.0});
  const Eigen::Matrix2Xd points = Eigen::Matrix2Xd::Zero(2, 2);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { truth.add(points, {0}); }).find("1 labels for 2 points; expected one per point"),
            npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>([&] { truth.add(points, {0, 2}); }).find("point 1 has label 2; expected 0 to 1"),
            npos);
}

TEST(ScoreTerrainMap, CountsEveryClassifiedCellWithAKnownTruth)
{
  TerrainMap map = twoByTwoMap();
  map.classProbabilities().col(0) << 0.9f, 0.1f; // asphalt
  map.classProbabilities().col(1) << 0.2f, 0.8f; // grass
  map.classProbabilities().col(2) << 0.7f, 0.3f; // asphalt; truth unknown
  map.observations() << 1, 1, 1, 0;             // cell 3 has no data: not scored
  const auto confusion = pcl_terrain::scoreTerrainMap(map, [](const TerrainMap::Position& centre) {
    return centre.y() > 1.0 ? no_class : 0; // the lower row is asphalt
  });
  EXPECT_EQ(confusion.counts()(0, 0), 1.0);
  EXPECT_EQ(confusion.counts()(0, 1), 1.0);
  EXPECT_EQ(confusion.counts().sum(), 2.0);
  EXPECT_DOUBLE_EQ(confusion.classificationRate(), 0.5);
}

TEST(ScoreElevation, RmseAndObstaclePrecisionRecallByHand)
{
  TerrainMap map = twoByTwoMap();
  // Mapped h: 0.0, 0.3, 0.5, NaN; true h: 0.1, 0.0, 0.6, 1.0 (τ = 0.15).
  map.heights() << 0.0f, 0.3f, 0.5f, NAN;
  const float truth_of[4] = {0.1f, 0.0f, 0.6f, 1.0f};
  const auto score = pcl_terrain::scoreElevation(
      map,
      [&](const TerrainMap::Position& centre) {
        return truth_of[static_cast<int>(centre.y()) * 2 + static_cast<int>(centre.x())];
      },
      0.15f);
  EXPECT_EQ(score.height_cells, 3);
  // (0.1² + 0.3² + 0.1²) / 3 = 0.11 / 3
  EXPECT_NEAR(score.rmse_m, std::sqrt(0.11 / 3.0), 1e-6);
  EXPECT_EQ(score.true_obstacles, 1);    // cell 2 (cell 3 has no mapped height)
  EXPECT_EQ(score.mapped_obstacles, 2);  // cells 1, 2
  EXPECT_EQ(score.correct_obstacles, 1); // cell 2
  EXPECT_DOUBLE_EQ(score.obstacle_precision, 0.5);
  EXPECT_DOUBLE_EQ(score.obstacle_recall, 1.0);
}

TEST(ScoreElevation, WithoutTruthOrObstaclesTheRatesAreNaN)
{
  TerrainMap map = twoByTwoMap();
  map.heights() << 0.0f, 0.0f, NAN, NAN;
  const auto unknown = pcl_terrain::scoreElevation(map, [](const TerrainMap::Position&) { return NAN; }, 0.15f);
  EXPECT_EQ(unknown.height_cells, 0);
  EXPECT_TRUE(std::isnan(unknown.rmse_m));
  const auto flat = pcl_terrain::scoreElevation(map, [](const TerrainMap::Position&) { return 0.0f; }, 0.15f);
  EXPECT_EQ(flat.rmse_m, 0.0);
  EXPECT_TRUE(std::isnan(flat.obstacle_precision));
  EXPECT_TRUE(std::isnan(flat.obstacle_recall));
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] {
              pcl_terrain::scoreElevation(map, [](const TerrainMap::Position&) { return 0.0f; }, -1.0f);
            }).find("obstacle_height = -1; expected a finite τ >= 0"),
            npos);
}

} // namespace
