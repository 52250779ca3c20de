// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <hand_grids.h>

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/cell_labels.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using pcl_terrain::no_class;

TEST(CellLabels, MajorityInAnotherClassListFollowsTheNames)
{
  // Column 0: two grass, one asphalt → grass; column 1: obstacle; column 2: empty.
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f, -1.0f, -1.0f, 0.0f});
  const std::vector<std::string> data_classes{"asphalt", "grass", "obstacle"};
  const std::vector<int> labels{1, 0, 1, 2};
  EXPECT_EQ(pcl_terrain::majorityCellLabels(grid, labels, 3), (std::vector<int>{1, 2, no_class}));
  // A model of (grass, gravel, asphalt): grass is its 0; obstacle is not among its classes.
  EXPECT_EQ(pcl_terrain::majorityCellLabels(grid, labels, data_classes, {"grass", "gravel", "asphalt"}),
            (std::vector<int>{0, no_class, no_class}));
  EXPECT_EQ(pcl_terrain::majorityCellLabels(grid, labels, data_classes, {"obstacle", "grass"}),
            (std::vector<int>{1, 0, no_class}));
}

TEST(CellLabels, MajorityInAnotherClassListRejectsLabelsOutsideTheirClasses)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidInput>(
                [&] { pcl_terrain::majorityCellLabels(grid, {3}, {"asphalt", "grass"}, {"grass"}); })
                .find("point 0 has label 3; expected -1 or a class in [0, 2)"),
            std::string::npos);
}

TEST(CellLabels, PointLabelsFromCellsGiveEachPointItsCellsClass)
{
  // Points 0, 1 in column 0, point 2 in column 1, point 3 (y = 5) outside the grid.
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f, -1.0f, 0.0f, 5.0f});
  EXPECT_EQ(pcl_terrain::pointLabelsFromCells(grid, {2, 0, 1}), (std::vector<int>{2, 2, 0, no_class}));
  EXPECT_EQ(pcl_terrain_test::errorMessage<pcl_terrain::InvalidInput>([&] { pcl_terrain::pointLabelsFromCells(grid, {1}); }),
            "[pcl_terrain::pointLabelsFromCells] 1 cell labels for a grid of 3 cells; expected one per cell");
}

} // namespace
