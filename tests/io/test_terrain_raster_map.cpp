// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/terrain_raster_map.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

/** 4 × 2 raster cells of 0.5 m at (10, 20), classes grass, obstacle, asphalt, with one cell
 * without label:
 *   row 0 (y ∈ [20.5, 21)): grass    grass  obstacle  —
 *   row 1 (y ∈ [20, 20.5)): asphalt  grass  asphalt   asphalt */
pcl_terrain::io::TerrainRaster
handRaster()
{
  pcl_terrain::io::TerrainRaster raster;
  raster.resolution_m = 0.5;
  raster.origin_m = Eigen::Vector2d(10.0, 20.0);
  raster.class_names = {"grass", "obstacle", "asphalt"};
  raster.classes = (cv::Mat_<std::uint8_t>(2, 4) << 0, 0, 1, pcl_terrain::io::drive_no_label, 2, 0, 2, 2);
  return raster;
}

TEST(TerrainMapOfRaster, CellsTakeTheClassUnderTheirCentreInTheMapsNumbering)
{
  // 0.25 m cells: 8 × 4 over the raster's 2 m × 1 m.
  const TerrainMap map = pcl_terrain::io::terrainMapOfRaster(handRaster(), {"asphalt", "grass"}, 0.25);
  ASSERT_EQ(map.size().x(), 8);
  ASSERT_EQ(map.size().y(), 4);
  EXPECT_EQ(map.origin(), TerrainMap::Position(10.0, 20.0));
  const auto classAt = [&](double x, double y) {
    TerrainMap::Index index;
    EXPECT_TRUE(map.index(TerrainMap::Position(x, y), index));
    return map.mostProbableClass(map.linearIndex(index));
  };
  EXPECT_EQ(classAt(10.1, 20.1), 0);  // asphalt
  EXPECT_EQ(classAt(10.6, 20.1), 1);  // grass
  EXPECT_EQ(classAt(10.1, 20.9), 1);  // grass
  EXPECT_EQ(classAt(11.1, 20.9), pcl_terrain::no_class); // obstacle: not a map class
  EXPECT_EQ(classAt(11.9, 20.9), pcl_terrain::no_class); // no label
  EXPECT_EQ(classAt(11.9, 20.1), 0);
  TerrainMap::Index index;
  ASSERT_TRUE(map.index(TerrainMap::Position(10.1, 20.1), index));
  EXPECT_FLOAT_EQ(map.classProbabilities()(0, map.linearIndex(index)), 1.0f);
  EXPECT_EQ(map.observations()[static_cast<std::size_t>(map.linearIndex(index))], 1u);
  ASSERT_TRUE(map.index(TerrainMap::Position(11.1, 20.9), index));
  EXPECT_TRUE(std::isnan(map.classProbabilities()(0, map.linearIndex(index))));
  EXPECT_EQ(map.observations()[static_cast<std::size_t>(map.linearIndex(index))], 0u);
}

TEST(TerrainMapOfRaster, BadArgumentsAreNamed)
{
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidInput>([] { pcl_terrain::io::terrainMapOfRaster(handRaster(), {"tiles"}); }),
            "[pcl_terrain::io::terrainMapOfRaster] the terrain raster shares no class with the 1 map classes; expected "
            "at least one");
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>([] { pcl_terrain::io::terrainMapOfRaster(handRaster(), {}); }),
            "[pcl_terrain::io::terrainMapOfRaster] no class names; expected the map's classes");
  EXPECT_EQ(errorMessage<pcl_terrain::InvalidParameter>(
                [] { pcl_terrain::io::terrainMapOfRaster(handRaster(), {"grass"}, -0.2); }),
            "[pcl_terrain::io::terrainMapOfRaster] resolution_m = -0.2; expected > 0");
}

} // namespace
