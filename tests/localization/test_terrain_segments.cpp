// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/localization/terrain_segments.h>

#include <gtest/gtest.h>

namespace {

using pcl_terrain::TerrainMap;
using pcl_terrain::TerrainSegments;

/** 4 × 3 cells of 1 m, classes by row (−: no data):
 *   iy = 2: 0 0 1 1
 *   iy = 1: 1 0 1 −
 *   iy = 0: 0 0 1 0 */
TerrainMap
segmentsMap()
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.resolution = 1.0;
  parameters.class_names = {"asphalt", "grass"};
  TerrainMap map(parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(4, 3));
  const int classes[12] = {0, 0, 1, 0, 1, 0, 1, -1, 0, 0, 1, 1};
  for (int cell = 0; cell < 12; ++cell) {
    if (classes[cell] < 0)
      continue;
    map.classProbabilities()(classes[cell], cell) = 0.8f;
    map.classProbabilities()(1 - classes[cell], cell) = 0.2f;
    map.observations()[cell] = 1;
  }
  return map;
}

int
at(const TerrainSegments& segments, int ix, int iy)
{
  return segments.segmentAt(TerrainMap::Position(ix + 0.5, iy + 0.5));
}

TEST(TerrainSegments, FourConnectedRegionsOfOneClass)
{
  const TerrainSegments segments(segmentsMap());
  // Numbered by first cell: 0 = the asphalt on the left, 1 = the grass column and its top-right
  // cell, 2 = the lone asphalt cell at (3, 0), 3 = the lone grass cell at (0, 1).
  ASSERT_EQ(segments.segmentCount(), 4);
  for (const auto& cell : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 2}, {1, 2}})
    EXPECT_EQ(at(segments, cell.first, cell.second), 0) << cell.first << ", " << cell.second;
  for (const auto& cell : {std::pair{2, 0}, {2, 1}, {2, 2}, {3, 2}})
    EXPECT_EQ(at(segments, cell.first, cell.second), 1) << cell.first << ", " << cell.second;
  EXPECT_EQ(at(segments, 3, 0), 2);
  EXPECT_EQ(at(segments, 0, 1), 3);
  EXPECT_EQ(segments.segmentClass(0), 0);
  EXPECT_EQ(segments.segmentClass(1), 1);
  EXPECT_EQ(segments.segmentClass(2), 0);
  EXPECT_EQ(segments.segmentClass(3), 1);
}

TEST(TerrainSegments, NoDataAndOffTheMapBelongToNoSegment)
{
  const TerrainSegments segments(segmentsMap());
  EXPECT_EQ(at(segments, 3, 1), -1);
  EXPECT_EQ(segments.segmentAt(TerrainMap::Position(-0.1, 0.5)), -1);
  EXPECT_EQ(segments.segmentAt(TerrainMap::Position(4.0, 0.5)), -1);
  EXPECT_EQ(segments.segmentAt(TerrainMap::Position(0.5, 3.2)), -1);
}

TEST(TerrainSegments, IsNearWithinTheToleranceOfASegmentsCells)
{
  const TerrainSegments segments(segmentsMap());
  const int right_column = at(segments, 2, 1); // the grass column ix = 2 (with (3, 2))
  const TerrainMap::Position inside(2.5, 1.5), left_of_it(1.7, 1.5), far_left(0.5, 0.5);
  EXPECT_TRUE(segments.isNear(inside, right_column, 0.0));
  EXPECT_FALSE(segments.isNear(left_of_it, right_column, 0.0));
  EXPECT_FALSE(segments.isNear(left_of_it, right_column, 0.29));
  EXPECT_TRUE(segments.isNear(left_of_it, right_column, 0.31)); // 0.3 m from the column's left edge
  EXPECT_FALSE(segments.isNear(far_left, right_column, 1.49));
  EXPECT_TRUE(segments.isNear(far_left, right_column, 1.51));
  // Off the map, below the corner (2, 0) of cell (2, 0): √2 m and 1 m (0.6² + 0.8²) from it.
  EXPECT_FALSE(segments.isNear(TerrainMap::Position(1.0, -1.0), right_column, 1.4));
  EXPECT_TRUE(segments.isNear(TerrainMap::Position(1.4, -0.8), right_column, 1.01));
  EXPECT_FALSE(segments.isNear(TerrainMap::Position(1.4, -0.8), right_column, 0.99));
  EXPECT_FALSE(segments.isNear(inside, -1, 10.0));
}

} // namespace
