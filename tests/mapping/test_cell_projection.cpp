// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/mapping/cell_projection.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using pcl_terrain::CellProjector;
using pcl_terrain::GridGeometry;
using pcl_terrain::InvalidInput;
using pcl_terrain::MapObservation;
using pcl_terrain::ProbabilityMatrix;
using pcl_terrain::ProjectionMethod;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

/** A grid of 2 rows (x ∈ [0, 0.4)) × 2 columns (y ∈ [−0.2, 0.2)) of 20 cm cells. */
GridGeometry
twoByTwo()
{
  GridGeometry grid;
  grid.x_min = 0.0f;
  grid.x_max = 0.4f;
  grid.y_min = -0.2f;
  grid.y_max = 0.2f;
  grid.cell_size = 0.2f;
  return grid;
}

/** Cell c (row · 2 + col) is 0.1 · (c + 1) asphalt, the rest grass. */
ProbabilityMatrix
rampProbabilities()
{
  ProbabilityMatrix p(4, 2);
  for (int c = 0; c < 4; ++c)
    p.row(c) << 0.1f * static_cast<float>(c + 1), 1.0f - 0.1f * static_cast<float>(c + 1);
  return p;
}

/** A one-cell map whose lattice has an edge at (corner_x, corner_y). */
TerrainMap
mapWithCornerAt(double corner_x, double corner_y)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  return TerrainMap(parameters, TerrainMap::Position(corner_x + 0.1, corner_y + 0.1));
}

/** The observed column of the map cell containing (x, y), or -1. */
int
columnAt(const TerrainMap& map, const MapObservation& seen, double x, double y)
{
  TerrainMap::Index index;
  if (!map.index(TerrainMap::Position(x, y), index))
    return -1;
  for (std::size_t i = 0; i < seen.cells.size(); ++i)
    if (seen.cells[i] == map.linearIndex(index))
      return static_cast<int>(i);
  return -1;
}

Eigen::Isometry3d
translation(double x, double y)
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  return pose;
}

TEST(CellProjector, AlignedGridFillsOneMapCellPerGridCell)
{
  TerrainMap map = mapWithCornerAt(0.0, 0.0);
  const MapObservation seen = CellProjector().project(twoByTwo(), translation(0.0, 0.0), rampProbabilities(),
                                                      std::vector<bool>(4, true), map);
  ASSERT_EQ(seen.cells.size(), 4u);
  for (int c = 0; c < 4; ++c) {
    const int column = columnAt(map, seen, 0.1 + 0.2 * (c / 2), -0.1 + 0.2 * (c % 2));
    ASSERT_GE(column, 0);
    EXPECT_NEAR(seen.probabilities(0, column), 0.1f * static_cast<float>(c + 1), 1e-6f);
    EXPECT_NEAR(seen.coverage[static_cast<std::size_t>(column)], 1.0f, 1e-5f);
  }
  EXPECT_TRUE(std::is_sorted(seen.cells.begin(), seen.cells.end()));
}

TEST(CellProjector, HalfCellShiftAveragesNeighboursByArea)
{
  // Shifted by 0.1 m along x the grid's rows cover x ∈ [0.1, 0.3) and [0.3, 0.5): the map column
  // x ∈ [0.2, 0.4) holds half of row 0 and half of row 1, the outer columns half a row each.
  // Far from the origin (1 km) the weights must be the same.
  for (const double offset : {0.0, 1000.0}) {
    TerrainMap map = mapWithCornerAt(offset, 0.0);
    const MapObservation seen = CellProjector().project(twoByTwo(), translation(offset + 0.1, 0.0), rampProbabilities(),
                                                        std::vector<bool>(4, true), map);
    ASSERT_EQ(seen.cells.size(), 6u) << offset;
    const int middle_right = columnAt(map, seen, offset + 0.3, -0.1), first_right = columnAt(map, seen, offset + 0.1, -0.1);
    const int last_left = columnAt(map, seen, offset + 0.5, 0.1);
    ASSERT_GE(middle_right, 0);
    ASSERT_GE(first_right, 0);
    ASSERT_GE(last_left, 0);
    // Cells 0 (row 0, col 0: 0.1) and 2 (row 1, col 0: 0.3), half each: (0.05 + 0.15) / 1.
    EXPECT_NEAR(seen.probabilities(0, middle_right), 0.2f, 1e-5f) << offset;
    EXPECT_NEAR(seen.coverage[static_cast<std::size_t>(middle_right)], 1.0f, 1e-4f) << offset;
    EXPECT_NEAR(seen.probabilities(0, first_right), 0.1f, 1e-5f) << offset;
    EXPECT_NEAR(seen.coverage[static_cast<std::size_t>(first_right)], 0.5f, 1e-4f) << offset;
    EXPECT_NEAR(seen.probabilities(0, last_left), 0.4f, 1e-5f) << offset;
    EXPECT_NEAR(seen.probabilities.colwise().sum().minCoeff(), 1.0f, 1e-6f);
  }
}

TEST(CellProjector, TurnedCellSpreadsOverFiveMapCellsByArea)
{
  // One grid cell turned 45° about its centre, which is a map cell's centre: the map cell keeps
  // 2√2 − 2 of it, each edge neighbour a corner triangle of (1 − (2√2 − 2)) / 4.
  GridGeometry one = twoByTwo();
  one.x_max = 0.2f;
  one.y_min = 0.0f;
  // The cell's centre (0.1, 0.1) turned about the origin by 45° and moved back onto (0.1, 0.1).
  Eigen::Isometry3d map_T_ground = Eigen::Isometry3d::Identity();
  map_T_ground.linear() = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  map_T_ground.translation() = Eigen::Vector3d(0.1, 0.1, 0.0) - map_T_ground.linear() * Eigen::Vector3d(0.1, 0.1, 0.0);
  ProbabilityMatrix p(1, 2);
  p << 0.25f, 0.75f;
  TerrainMap map = mapWithCornerAt(0.0, 0.0);
  const MapObservation seen = CellProjector().project(one, map_T_ground, p, {true}, map);
  ASSERT_EQ(seen.cells.size(), 5u);
  const float centre = 2.0f * std::sqrt(2.0f) - 2.0f;
  EXPECT_NEAR(seen.coverage[static_cast<std::size_t>(columnAt(map, seen, 0.1, 0.1))], centre, 1e-5f);
  for (const auto& [x, y] : {std::pair{0.3, 0.1}, std::pair{-0.1, 0.1}, std::pair{0.1, 0.3}, std::pair{0.1, -0.1}})
    EXPECT_NEAR(seen.coverage[static_cast<std::size_t>(columnAt(map, seen, x, y))], (1.0f - centre) / 4.0f, 1e-5f);
  for (int column = 0; column < 5; ++column)
    EXPECT_NEAR(seen.probabilities(0, column), 0.25f, 1e-6f);
}

TEST(CellProjector, CentrePointRuleTakesTheCellUnderEachCentre)
{
  // Shifted by 0.05 m, each centre lies in one map cell; with 0.1 m two centres would share one.
  TerrainMap map = mapWithCornerAt(0.0, 0.0);
  const MapObservation seen = CellProjector(ProjectionMethod::centre_point)
                                  .project(twoByTwo(), translation(0.05, 0.0), rampProbabilities(), std::vector<bool>(4, true), map);
  ASSERT_EQ(seen.cells.size(), 4u);
  EXPECT_NEAR(seen.probabilities(0, columnAt(map, seen, 0.35, 0.1)), 0.4f, 1e-6f);
  EXPECT_EQ(seen.coverage[0], 1.0f);
}

TEST(CellProjector, UnclassifiedCellsAreLeftOutAndTheMapGrows)
{
  TerrainMap map = mapWithCornerAt(0.0, 0.0);
  const MapObservation seen =
      CellProjector().project(twoByTwo(), translation(10.0, -5.0), rampProbabilities(), {false, false, false, true}, map);
  ASSERT_EQ(seen.cells.size(), 1u);
  EXPECT_NEAR(seen.probabilities(0, 0), 0.4f, 1e-6f);
  EXPECT_TRUE(map.isInside(TerrainMap::Position(10.3, -4.9)));
  EXPECT_EQ(columnAt(map, seen, 10.3, -4.9), 0);
  const MapObservation none = CellProjector().project(twoByTwo(), translation(0, 0), rampProbabilities(), std::vector<bool>(4, false), map);
  EXPECT_TRUE(none.cells.empty());
  EXPECT_EQ(none.probabilities.rows(), 2);
}

TEST(CellProjector, BadInputsThrowNamingWhatIsWrong)
{
  TerrainMap map = mapWithCornerAt(0.0, 0.0);
  const CellProjector projector;
  const std::vector<bool> all(4, true);
  EXPECT_NE(errorMessage<InvalidInput>([&] { projector.project(twoByTwo(), translation(0, 0), ProbabilityMatrix(4, 3), all, map); })
                .find("probabilities are 4 x 3; expected 4 grid cells x 2 map classes"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] { projector.project(twoByTwo(), translation(0, 0), rampProbabilities(), {true}, map); })
                .find("classified has 1 entries; expected 4"),
            std::string::npos);
  ProbabilityMatrix negative = rampProbabilities();
  negative(2, 0) = -0.5f;
  EXPECT_NE(errorMessage<InvalidInput>([&] { projector.project(twoByTwo(), translation(0, 0), negative, all, map); })
                .find("probabilities of grid cell 2 = (-0.5, 0.7); expected finite values >= 0"),
            std::string::npos);
  Eigen::Isometry3d nan_pose = translation(NAN, 0.0);
  EXPECT_NE(errorMessage<InvalidInput>([&] { projector.project(twoByTwo(), nan_pose, rampProbabilities(), all, map); })
                .find("map_T_ground is not finite"),
            std::string::npos);
}

TEST(ProjectionMethod, NamesRoundTrip)
{
  EXPECT_EQ(pcl_terrain::projectionMethodFromName("centre_point"), ProjectionMethod::centre_point);
  EXPECT_EQ(pcl_terrain::projectionMethodFromName(pcl_terrain::projectionMethodName(ProjectionMethod::clipped_area)),
            ProjectionMethod::clipped_area);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([] { pcl_terrain::projectionMethodFromName("nearest"); })
                .find("projection = nearest; expected clipped_area or centre_point"),
            std::string::npos);
}

} // namespace
