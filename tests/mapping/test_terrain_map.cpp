// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include "error_message.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::InvalidParameter;
using pcl_terrain::TerrainMap;
using pcl_terrain::TerrainMapParameters;
using pcl_terrain_test::errorMessage;

TerrainMapParameters
twoClasses()
{
  TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass"};
  parameters.object_class_names = {"tree"};
  return parameters;
}

/** Gives every cell content derived from its centre, so that moves can be checked by position. */
void
fillByPosition(TerrainMap& map)
{
  for (auto it = map.begin(); it != map.end(); ++it) {
    const TerrainMap::Position p = map.position(*it);
    const int cell = it.linearIndex();
    const float a = static_cast<float>(0.5 + 0.01 * std::sin(p.x() + 3.0 * p.y()));
    map.classProbabilities().col(cell) << a, 1.0f - a;
    map.objectProbabilities()(0, cell) = static_cast<float>(p.y());
    map.heights()[cell] = static_cast<float>(p.x());
    map.heightVariances()[cell] = static_cast<float>(p.x() * p.y());
    map.observations()[cell] = static_cast<std::uint32_t>(cell + 1);
    map.stamps()[cell] = 10.0 * p.x() + p.y();
  }
}

void
expectFilledByPosition(const TerrainMap& before, const TerrainMap& after)
{
  for (auto it = before.begin(); it != before.end(); ++it) {
    const TerrainMap::Position p = before.position(*it);
    TerrainMap::Index moved;
    ASSERT_TRUE(after.index(p, moved));
    EXPECT_TRUE(after.position(moved).isApprox(p));
    const int from = it.linearIndex(), to = after.linearIndex(moved);
    EXPECT_EQ(after.classProbabilities().col(to), before.classProbabilities().col(from));
    EXPECT_EQ(after.objectProbabilities()(0, to), before.objectProbabilities()(0, from));
    EXPECT_EQ(after.heights()[to], before.heights()[from]);
    EXPECT_EQ(after.heightVariances()[to], before.heightVariances()[from]);
    EXPECT_EQ(after.observations()[to], before.observations()[from]);
    EXPECT_EQ(after.stamps()[to], before.stamps()[from]);
  }
}

int
cellsWithData(const TerrainMap& map)
{
  int count = 0;
  for (int c = 0; c < map.cellCount(); ++c)
    count += map.hasData(c) ? 1 : 0;
  return count;
}

TEST(TerrainMap, StartsAsOneEmptyCellCentredOnThePosition)
{
  const TerrainMap map(twoClasses(), TerrainMap::Position(1.0, 2.0));
  EXPECT_TRUE((map.size() == TerrainMap::Size(1, 1)).all());
  EXPECT_TRUE(map.origin().isApprox(TerrainMap::Position(0.9, 1.9)));
  EXPECT_TRUE(map.position(TerrainMap::Index(0, 0)).isApprox(TerrainMap::Position(1.0, 2.0)));
  EXPECT_TRUE(map.classProbabilities().col(0).array().isNaN().all());
  EXPECT_TRUE(std::isnan(map.heights()[0]));
  EXPECT_TRUE(std::isnan(map.stamps()[0]));
  EXPECT_EQ(map.observations()[0], 0u);
  EXPECT_FALSE(map.hasData(0));
  EXPECT_EQ(map.mostProbableClass(0), pcl_terrain::no_class);
}

TEST(TerrainMap, IndexAndPositionAreInverse)
{
  TerrainMapParameters parameters = twoClasses();
  parameters.min_cells_x = 7;
  parameters.min_cells_y = 5;
  const TerrainMap map(parameters, TerrainMap::Position(-3.0, 4.0));
  EXPECT_EQ(map.cellCount(), 35);
  EXPECT_TRUE(map.length().isApprox(TerrainMap::Length(1.4, 1.0)));
  int visited = 0;
  for (auto it = map.begin(); it != map.end(); ++it, ++visited) {
    EXPECT_EQ(it.linearIndex(), visited);
    EXPECT_EQ(map.linearIndex(*it), visited);
    EXPECT_TRUE((map.indexOf(visited) == *it).all());
    TerrainMap::Index back;
    ASSERT_TRUE(map.index(map.position(*it), back));
    EXPECT_TRUE((back == *it).all());
    // Points just inside the cell's square map to the cell.
    const Eigen::AlignedBox2d box = map.cellBox(*it);
    for (const TerrainMap::Position& inside : {TerrainMap::Position(box.min().array() + 1e-9), TerrainMap::Position(box.max().array() - 1e-9)}) {
      ASSERT_TRUE(map.index(inside, back));
      EXPECT_TRUE((back == *it).all());
    }
    EXPECT_NEAR(box.sizes().x(), 0.2, 1e-12);
  }
  EXPECT_EQ(visited, 35);
  TerrainMap::Index untouched(-7, -7);
  EXPECT_FALSE(map.index(map.origin() + TerrainMap::Position(1.4 + 1e-9, 0.5), untouched));
  EXPECT_FALSE(map.index(map.origin() - TerrainMap::Position(1e-9, 0.0), untouched));
  EXPECT_FALSE(map.index(TerrainMap::Position(NAN, 4.0), untouched));
  EXPECT_TRUE((untouched == TerrainMap::Index(-7, -7)).all());
}

struct GrowthCase {
  const char* name;
  Eigen::Vector2d point; // relative to the map's centre
  TerrainMap::Size size;
  TerrainMap::Index shift;
};

void
PrintTo(const GrowthCase& growth, std::ostream* out)
{
  *out << growth.name;
}

class TerrainMapGrowth : public ::testing::TestWithParam<GrowthCase> {};

TEST_P(TerrainMapGrowth, DoublingTowardsABorderKeepsEveryCell)
{
  TerrainMapParameters parameters = twoClasses();
  parameters.min_cells_x = 4;
  parameters.min_cells_y = 2;
  TerrainMap map(parameters, TerrainMap::Position(5.0, -1.0));
  fillByPosition(map);
  const TerrainMap before = map;
  const Eigen::Vector2d point = TerrainMap::Position(5.0, -1.0) + GetParam().point;
  const TerrainMap::Index shift = map.grow(Eigen::AlignedBox2d(point, point));
  EXPECT_TRUE((map.size() == GetParam().size).all());
  EXPECT_TRUE((shift == GetParam().shift).all());
  EXPECT_TRUE(map.isInside(point));
  EXPECT_EQ(map.growthCount(), 1);
  expectFilledByPosition(before, map);
  EXPECT_EQ(cellsWithData(map), before.cellCount());
  // An old Index moves by the shift.
  EXPECT_TRUE(map.position(TerrainMap::Index(1, 1) + shift).isApprox(before.position(TerrainMap::Index(1, 1))));
}

// The map covers x ∈ [4.6, 5.4), y ∈ [−1.2, −0.8); one cell past a border doubles that way.
INSTANTIATE_TEST_SUITE_P(EachDirection, TerrainMapGrowth,
                         ::testing::Values(GrowthCase{"minus_x", {-0.5, 0.0}, {8, 2}, {4, 0}},
                                           GrowthCase{"plus_x", {0.45, 0.0}, {8, 2}, {0, 0}},
                                           GrowthCase{"minus_y", {0.0, -0.3}, {4, 4}, {0, 2}},
                                           GrowthCase{"plus_y", {0.0, 0.25}, {4, 4}, {0, 0}},
                                           GrowthCase{"exactly_on_the_upper_border", {0.4, 0.0}, {8, 2}, {0, 0}},
                                           GrowthCase{"diagonal", {-0.5, 0.3}, {8, 4}, {4, 0}}),
                         [](const auto& test) { return std::string(test.param.name); });

TEST(TerrainMap, FarRegionDoublesRepeatedlyToPowersOfTwo)
{
  TerrainMap map(twoClasses());
  fillByPosition(map);
  const TerrainMap before = map;
  // From one cell at [−0.1, 0.1)²: reaching x = 10 m needs 64 cells along +x (−0.1 + 64 · 0.2 =
  // 12.7), and y = −3 m 16 cells with 15 added below (−0.1 − 15 · 0.2 = −3.1).
  map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, -3.0), Eigen::Vector2d(10.0, 0.0)));
  EXPECT_TRUE((map.size() == TerrainMap::Size(64, 16)).all());
  EXPECT_TRUE(map.origin().isApprox(TerrainMap::Position(-0.1, -3.1)));
  expectFilledByPosition(before, map);
  EXPECT_TRUE((map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(2.0, -0.5))) == 0).all());
  EXPECT_EQ(map.growthCount(), 1);
}

TEST(TerrainMap, GrowingPastTheSizeLimitThrowsAndKeepsTheMap)
{
  TerrainMapParameters parameters = twoClasses();
  parameters.max_cells = 1024;
  TerrainMap map(parameters);
  map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(5.0, 5.0)));
  EXPECT_TRUE((map.size() == TerrainMap::Size(32, 32)).all());
  const std::string message =
      errorMessage<InvalidInput>([&] { map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(1000.0, 0.0), Eigen::Vector2d(1000.0, 0.0))); });
  EXPECT_NE(message.find("needs more than max_cells = 1024 cells (map of 32 x 32 cells"), std::string::npos) << message;
  EXPECT_NE(message.find("x in [1000, 1000]"), std::string::npos) << message;
  EXPECT_TRUE((map.size() == TerrainMap::Size(32, 32)).all());
}

TEST(TerrainMap, InvalidRegionOrParametersThrow)
{
  TerrainMap map(twoClasses());
  EXPECT_NE(errorMessage<InvalidParameter>([&] { map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(0, NAN), Eigen::Vector2d(1, 1))); })
                .find("expected a finite, non-empty box"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { map.grow(Eigen::AlignedBox2d()); }).find("expected a finite, non-empty box"),
            std::string::npos);

  TerrainMapParameters bad = twoClasses();
  bad.resolution = -0.2;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap{bad}; }).find("resolution = -0.2; expected > 0"), std::string::npos);
  bad = twoClasses();
  bad.class_names.clear();
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap{bad}; }).find("classes = 0; expected >= 1"), std::string::npos);
  bad = twoClasses();
  bad.min_cells_x = 0;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap{bad}; }).find("min_cells_x = 0; expected >= 1"), std::string::npos);
  bad = twoClasses();
  bad.min_cells_x = bad.min_cells_y = 4;
  bad.max_cells = 15;
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap{bad}; }).find("max_cells = 15; expected in [16, "), std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap(twoClasses(), TerrainMap::Position(0, 0), TerrainMap::Size(0, 3)); })
                .find("size = 0 x 3 cells; expected at least 1 x 1"),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidParameter>([&] { TerrainMap(twoClasses(), TerrainMap::Position(INFINITY, 0), TerrainMap::Size(1, 1)); })
                .find("expected finite coordinates"),
            std::string::npos);
}

TEST(TerrainMap, ShrinkToFitKeepsTheCellsWithDataInPlace)
{
  TerrainMap map(twoClasses());
  map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(-3.0, -3.0), Eigen::Vector2d(3.0, 3.0)));
  const TerrainMap::Position a(-1.05, 0.35), b(0.75, 1.55);
  TerrainMap::Index ia, ib;
  ASSERT_TRUE(map.index(a, ia));
  ASSERT_TRUE(map.index(b, ib));
  map.heights()[map.linearIndex(ia)] = 0.5f;
  map.observations()[map.linearIndex(ib)] = 3;
  map.classProbabilities().col(map.linearIndex(ib)) << 0.25f, 0.75f;
  map.shrinkToFit();
  // a and b are 9 cells apart along x and 6 along y.
  EXPECT_TRUE((map.size() == TerrainMap::Size(10, 7)).all());
  ASSERT_TRUE(map.index(a, ia));
  ASSERT_TRUE(map.index(b, ib));
  EXPECT_TRUE((ia == TerrainMap::Index(0, 0)).all());
  EXPECT_TRUE((ib == TerrainMap::Index(9, 6)).all());
  EXPECT_EQ(map.heights()[map.linearIndex(ia)], 0.5f);
  EXPECT_EQ(map.mostProbableClass(map.linearIndex(ib)), 1);
  EXPECT_EQ(cellsWithData(map), 2);
}

TEST(TerrainMap, ShrinkToFitOfAnEmptyMapLeavesOneCell)
{
  TerrainMap map(twoClasses());
  map.grow(Eigen::AlignedBox2d(Eigen::Vector2d(-3.0, -3.0), Eigen::Vector2d(3.0, 3.0)));
  map.shrinkToFit();
  EXPECT_EQ(map.cellCount(), 1);
}

TEST(TerrainMap, CropKeepsTheCellsOverlappingTheWindowInPlace)
{
  TerrainMapParameters parameters = twoClasses();
  parameters.resolution = 0.5;
  TerrainMap map(parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(8, 6)); // x in [0, 4], y in [0, 3]
  fillByPosition(map);
  const TerrainMap before = map;
  // x in [0.7, 2.0] touches cells 1 to 3 (2.0 is cell 4's lower edge: no area); y in [0.4, 1.2]
  // cells 0 to 2.
  map.crop(Eigen::AlignedBox2d(Eigen::Vector2d(0.7, 0.4), Eigen::Vector2d(2.0, 1.2)));
  EXPECT_TRUE((map.size() == TerrainMap::Size(3, 3)).all());
  EXPECT_TRUE(map.origin().isApprox(TerrainMap::Position(0.5, 0.0)));
  expectFilledByPosition(map, before); // every kept cell as it was at its position
  // A window reaching 1 m past the map on every side: the map's cells, and two rings of cells without data.
  TerrainMap wider = before;
  wider.crop(Eigen::AlignedBox2d(Eigen::Vector2d(-1.0, -1.0), Eigen::Vector2d(5.0, 4.0)));
  EXPECT_TRUE((wider.size() == TerrainMap::Size(12, 10)).all());
  EXPECT_TRUE(wider.origin().isApprox(TerrainMap::Position(-1.0, -1.0)));
  expectFilledByPosition(before, wider);
  EXPECT_EQ(cellsWithData(wider), before.cellCount());
}

TEST(TerrainMap, CropToAnEmptyOrOffTheMapWindowThrowsAndKeepsTheMap)
{
  TerrainMapParameters parameters = twoClasses();
  parameters.resolution = 0.25; // exact in binary: the borders below are exact
  parameters.max_cells = 400;
  TerrainMap map(parameters, TerrainMap::Position(0.0, 0.0), TerrainMap::Size(8, 8)); // x, y in [0, 2]
  const auto crop = [&](double x0, double y0, double x1, double y1) {
    return [&map, x0, y0, x1, y1] { map.crop(Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1))); };
  };
  const std::string empty = errorMessage<InvalidParameter>(crop(1.0, 0.0, 1.0, 2.0));
  EXPECT_NE(empty.find("[pcl_terrain::TerrainMap::crop] window x in [1, 1], y in [0, 2] m; expected finite bounds with min < max "
                       "on both axes"),
            std::string::npos)
      << empty;
  EXPECT_NE(errorMessage<InvalidParameter>(crop(0.0, 0.0, NAN, 1.0)).find("expected finite bounds"), std::string::npos);
  // Touching the map's east border at x = 2 shares no area with it.
  const std::string off = errorMessage<InvalidInput>(crop(2.0, 0.5, 3.0, 1.0));
  EXPECT_NE(off.find("window x in [2, 3], y in [0.5, 1] m is off the map, which covers x in [0, 2], y in [0, 2] m; expected a "
                     "window overlapping the map"),
            std::string::npos)
      << off;
  const std::string too_large = errorMessage<InvalidInput>(crop(-1.0, -1.0, 5.0, 5.0));
  EXPECT_NE(too_large.find("needs 24 x 24 cells; expected at most max_cells = 400"), std::string::npos) << too_large;
  EXPECT_TRUE((map.size() == TerrainMap::Size(8, 8)).all());
}

TEST(TerrainMap, BytesPerCellCountEveryLayer)
{
  // 2 classes + 1 object class + h + σ² as float, the count and the stamp.
  EXPECT_EQ(TerrainMap(twoClasses()).bytesPerCell(), 5 * 4u + 4u + 8u);
}

} // namespace
