// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <test_clouds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/segmentation/ground_plane.h>
#include <pcl_terrain/simulation/synthetic_frame.h>

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using pcl_terrain_test::makePoint;

using Cloud = pcl::PointCloud<pcl::PointXYZI>;
using Builder = pcl_terrain::TerrainGridBuilder<pcl::PointXYZI>;
using pcl_terrain::GridGeometry;
using pcl_terrain::TerrainGrid;

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float deg = 3.14159265358979f / 180.0f;

TerrainGrid
buildGrid(const Cloud::ConstPtr& cloud,
          const GridGeometry& geometry = {},
          const Eigen::Isometry3f& ground_T_sensor = Eigen::Isometry3f::Identity())
{
  Builder builder;
  builder.setGeometry(geometry);
  builder.setGroundTransform(ground_T_sensor);
  builder.setInputCloud(cloud);
  TerrainGrid grid;
  builder.compute(grid);
  return grid;
}

// A grid over an empty cloud: the geometry without any point.
TerrainGrid
emptyGrid(const GridGeometry& geometry)
{
  return buildGrid(pcl::make_shared<Cloud>(), geometry);
}

// --- geometry and indexing ----------------------------------------------------------------------

TEST(GridGeometry, RowsAndColumnsCoverTheExtent)
{
  const GridGeometry defaults;
  EXPECT_EQ(defaults.rows(), 40); // 8 m / 0.2 m, although 8 / 0.2f is 40.000002 in float
  EXPECT_EQ(defaults.cols(), 40);
  GridGeometry odd{-1.0f, 0.0f, 0.0f, 0.7f, 0.3f};
  EXPECT_EQ(odd.rows(), 4); // 1 m / 0.3 m: the last row reaches beyond x_max
  EXPECT_EQ(odd.cols(), 3);
  const TerrainGrid grid = emptyGrid(odd);
  EXPECT_EQ(grid.rows(), 4);
  EXPECT_EQ(grid.cols(), 3);
  EXPECT_EQ(grid.size(), 12);
}

TEST(TerrainGrid, LinearIndexIsRowTimesColsPlusColWithRowsForward)
{
  const TerrainGrid grid = emptyGrid({0.0f, 8.0f, -4.0f, 4.0f, 0.2f});
  // Row r covers x ∈ [0.2 r, 0.2 (r + 1)), column c covers y ∈ [−4 + 0.2 c, …).
  EXPECT_EQ(grid.cellAt(0.1f, -3.9f), 0);
  EXPECT_EQ(grid.cellAt(0.1f, -3.7f), 1);  // one step left: next column
  EXPECT_EQ(grid.cellAt(0.3f, -3.9f), 40); // one step forward: next row
  EXPECT_EQ(grid.cellAt(1.1f, 0.1f), 5 * 40 + 20);
  EXPECT_TRUE(grid.cellCentre(5 * 40 + 20).isApprox(Eigen::Vector3f(1.1f, 0.1f, 0.0f), 1e-6f));
}

TEST(TerrainGrid, CellAtAndCellCentreRoundTrip)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> corner(-10.0f, 10.0f);
  std::uniform_real_distribution<float> extent(0.5f, 12.0f);
  std::uniform_real_distribution<float> cell_size(0.05f, 0.5f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 50; ++trial) {
    GridGeometry geometry;
    geometry.x_min = corner(rng);
    geometry.x_max = geometry.x_min + extent(rng);
    geometry.y_min = corner(rng);
    geometry.y_max = geometry.y_min + extent(rng);
    geometry.cell_size = cell_size(rng);
    const TerrainGrid grid = emptyGrid(geometry);
    const float s = geometry.cell_size;

    // Every cell's centre lies in that cell.
    for (int cell = 0; cell < grid.size(); ++cell) {
      const Eigen::Vector3f centre = grid.cellCentre(cell);
      ASSERT_EQ(grid.cellAt(centre.x(), centre.y()), cell) << "trial " << trial;
      EXPECT_EQ(centre.z(), 0.0f);
    }
    // Every position inside the extent lies in the cell whose centre is within half a cell.
    for (int i = 0; i < 200; ++i) {
      const float x = geometry.x_min + unit(rng) * (geometry.x_max - geometry.x_min);
      const float y = geometry.y_min + unit(rng) * (geometry.y_max - geometry.y_min);
      const int cell = grid.cellAt(x, y);
      ASSERT_GE(cell, 0) << x << ", " << y;
      ASSERT_LT(cell, grid.size());
      const Eigen::Vector3f centre = grid.cellCentre(cell);
      EXPECT_LE(std::abs(x - centre.x()), 0.5f * s * (1.0f + 1e-4f));
      EXPECT_LE(std::abs(y - centre.y()), 0.5f * s * (1.0f + 1e-4f));
      const int row = static_cast<int>(std::floor((x - geometry.x_min) / s));
      const int col = static_cast<int>(std::floor((y - geometry.y_min) / s));
      EXPECT_EQ(cell, row * grid.cols() + col);
    }
  }
}

TEST(TerrainGrid, CellsAreHalfOpenAtTheBoundaries)
{
  const TerrainGrid grid = emptyGrid({0.0f, 8.0f, -4.0f, 4.0f, 0.25f});
  EXPECT_EQ(grid.cellAt(0.0f, -4.0f), 0);        // near right corner belongs to the grid
  EXPECT_EQ(grid.cellAt(0.25f, -4.0f), 32);      // a cell's lower edge belongs to it
  EXPECT_EQ(grid.cellAt(0.0f, -3.75f), 1);
  EXPECT_EQ(grid.cellAt(8.0f, 0.0f), -1);        // far edge: outside
  EXPECT_EQ(grid.cellAt(1.0f, 4.0f), -1);        // left edge: outside
  EXPECT_EQ(grid.cellAt(8.0f - 1e-4f, 4.0f - 1e-4f), grid.size() - 1); // the far left corner cell
  EXPECT_EQ(grid.cellAt(std::nextafter(0.0f, -1.0f), 0.0f), -1);
  EXPECT_EQ(grid.cellAt(1.0f, std::nextafter(-4.0f, -5.0f)), -1);
  EXPECT_EQ(grid.cellAt(nan, 0.0f), -1);
  EXPECT_EQ(grid.cellAt(1.0f, std::numeric_limits<float>::infinity()), -1);
  EXPECT_EQ(grid.cellAt(-1e30f, 1e30f), -1);
}

TEST(TerrainGrid, CellPolygonIsCounterClockwiseFromTheNearRightCorner)
{
  const TerrainGrid grid = emptyGrid({0.0f, 8.0f, -4.0f, 4.0f, 0.2f});
  const int cell = grid.cellAt(1.1f, 0.1f);
  const auto corners = grid.cellPolygon(cell);
  EXPECT_NEAR(corners[0].x(), 1.0f, 1e-5f);
  EXPECT_NEAR(corners[0].y(), 0.0f, 1e-5f);
  EXPECT_NEAR(corners[1].x(), 1.2f, 1e-5f);
  EXPECT_NEAR(corners[1].y(), 0.0f, 1e-5f);
  EXPECT_NEAR(corners[2].x(), 1.2f, 1e-5f);
  EXPECT_NEAR(corners[2].y(), 0.2f, 1e-5f);
  EXPECT_NEAR(corners[3].x(), 1.0f, 1e-5f);
  EXPECT_NEAR(corners[3].y(), 0.2f, 1e-5f);
  // Shoelace: positive area = counter-clockwise seen from above, equal to s².
  double area = 0.0;
  for (int i = 0; i < 4; ++i) {
    const auto& a = corners[i];
    const auto& b = corners[(i + 1) % 4];
    area += 0.5 * (static_cast<double>(a.x()) * b.y() - static_cast<double>(b.x()) * a.y());
  }
  EXPECT_NEAR(area, 0.04, 1e-6);
}

TEST(TerrainGrid, CellPolygonInSensorMapsBackToTheGroundPolygon)
{
  const pcl_terrain::GroundPlane plane = pcl_terrain::GroundPlane::fromMounting(0.5f, 25.0f * deg, 3.0f * deg);
  const Eigen::Isometry3f ground_T_sensor = plane.groundFromSensor();
  const TerrainGrid grid = buildGrid(pcl::make_shared<Cloud>(), {}, ground_T_sensor);
  EXPECT_TRUE(grid.groundFromSensor().isApprox(ground_T_sensor));
  EXPECT_TRUE(grid.sensorOrigin().isApprox(Eigen::Vector3f(0.0f, 0.0f, 0.5f), 1e-5f));
  for (const int cell : {0, 17, 801, grid.size() - 1}) {
    const auto ground = grid.cellPolygon(cell);
    const auto sensor = grid.cellPolygonInSensor(cell);
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE((ground_T_sensor * sensor[i]).isApprox(ground[i], 1e-5f)) << "cell " << cell << " corner " << i;
      // The corners lie on the ground plane as the sensor sees it.
      EXPECT_NEAR(plane.heightOf(sensor[i]), 0.0f, 1e-5f);
    }
  }
}

// --- building --------------------------------------------------------------------------------------

TEST(TerrainGridBuilder, CellHeightIsTheMaximumAndFlagsFollowTheThresholds)
{
  auto cloud = pcl::make_shared<Cloud>();
  // Cell A (x, y ≈ 1.1, 0.1): 10 low points, the highest at exactly the obstacle height.
  for (int i = 0; i < 9; ++i)
    cloud->push_back(makePoint(1.05f + 0.01f * static_cast<float>(i), 0.05f, 0.01f * static_cast<float>(i)));
  cloud->push_back(makePoint(1.15f, 0.15f, 0.15f));
  // Cell B (≈ 2.1, 0.1): 9 low points, one short of min_points.
  for (int i = 0; i < 9; ++i)
    cloud->push_back(makePoint(2.05f + 0.01f * static_cast<float>(i), 0.1f, -0.02f));
  // Cell C (≈ 3.1, 0.1): 12 points, one just above the obstacle height.
  for (int i = 0; i < 11; ++i)
    cloud->push_back(makePoint(3.02f + 0.01f * static_cast<float>(i), 0.1f, 0.0f));
  cloud->push_back(makePoint(3.1f, 0.1f, std::nextafter(0.15f, 1.0f)));
  // Cell D (≈ 4.1, 0.1): one point far above the ground.
  cloud->push_back(makePoint(4.1f, 0.1f, 1.3f));

  const TerrainGrid grid = buildGrid(cloud);
  const int a = grid.cellAt(1.1f, 0.1f), b = grid.cellAt(2.1f, 0.1f), c = grid.cellAt(3.1f, 0.1f),
            d = grid.cellAt(4.1f, 0.1f);
  EXPECT_EQ(grid.pointCount(a), 10);
  EXPECT_FLOAT_EQ(grid.height(a), 0.15f);
  EXPECT_FALSE(grid.isObstacle(a)); // "higher than the threshold": equal is not an obstacle
  EXPECT_TRUE(grid.isClassifiable(a));
  EXPECT_EQ(grid.pointCount(b), 9);
  EXPECT_FLOAT_EQ(grid.height(b), -0.02f);
  EXPECT_FALSE(grid.isObstacle(b));
  EXPECT_FALSE(grid.isClassifiable(b));
  EXPECT_EQ(grid.pointCount(c), 12);
  EXPECT_TRUE(grid.isObstacle(c));
  EXPECT_FALSE(grid.isClassifiable(c)); // an obstacle cell is not classified, however full
  EXPECT_EQ(grid.pointCount(d), 1);
  EXPECT_FLOAT_EQ(grid.height(d), 1.3f);
  EXPECT_TRUE(grid.isObstacle(d));
  // Every other cell is empty: NaN height, no flag.
  int empty = 0;
  for (int cell = 0; cell < grid.size(); ++cell)
    if (grid.pointCount(cell) == 0) {
      ++empty;
      EXPECT_TRUE(std::isnan(grid.height(cell)));
      EXPECT_FALSE(grid.isObstacle(cell));
      EXPECT_FALSE(grid.isClassifiable(cell));
    }
  EXPECT_EQ(empty, grid.size() - 4);

  // Other thresholds.
  Builder builder;
  builder.setInputCloud(cloud);
  builder.setObstacleHeight(0.1f);
  builder.setMinPoints(9);
  TerrainGrid other;
  builder.compute(other);
  EXPECT_TRUE(other.isObstacle(a));
  EXPECT_TRUE(other.isClassifiable(b));
}

TEST(TerrainGridBuilder, CountsPointsOutsideTheGridAndNonFinitePoints)
{
  auto cloud = pcl::make_shared<Cloud>();
  cloud->push_back(makePoint(1.0f, 0.0f, 0.0f));   // inside
  cloud->push_back(makePoint(-0.01f, 0.0f, 0.0f)); // behind the near edge
  cloud->push_back(makePoint(8.0f, 0.0f, 0.0f));   // on the far edge: outside
  cloud->push_back(makePoint(1.0f, 4.5f, 0.0f));   // left of the grid
  cloud->push_back(makePoint(1.0f, -4.5f, 0.0f));  // right of the grid
  cloud->push_back(makePoint(nan, nan, nan));      // not finite
  cloud->push_back(makePoint(1.0f, 1.0f, std::numeric_limits<float>::infinity()));
  cloud->push_back(makePoint(7.9f, 3.9f, 25.0f)); // inside, high above: still inside
  cloud->is_dense = false;
  const TerrainGrid grid = buildGrid(cloud);
  EXPECT_EQ(grid.pointsOutside(), 6u);
  int stored = 0;
  for (int cell = 0; cell < grid.size(); ++cell)
    stored += grid.pointCount(cell);
  EXPECT_EQ(stored, 2);
  EXPECT_EQ(grid.pointCount(grid.cellAt(7.9f, 3.9f)), 1);
}

// Brute force: transform every point, find its cell by the definition, collect per cell in input
// order; the grid's compressed storage must hold exactly that.
void
expectMatchesBruteForce(const TerrainGrid& grid,
                        const Cloud& cloud,
                        const pcl::Indices& indices,
                        const Eigen::Isometry3f& ground_T_sensor,
                        const GridGeometry& geometry)
{
  std::vector<std::vector<pcl::index_t>> members(grid.size());
  std::vector<std::vector<float>> heights(grid.size());
  std::size_t outside = 0;
  for (const auto index : indices) {
    const auto& p = cloud[index];
    if (!pcl::isXYZFinite(p)) {
      ++outside;
      continue;
    }
    const Eigen::Vector3f g = ground_T_sensor.linear() * p.getVector3fMap() + ground_T_sensor.translation();
    const float row = std::floor((g.x() - geometry.x_min) / geometry.cell_size);
    const float col = std::floor((g.y() - geometry.y_min) / geometry.cell_size);
    if (row < 0.0f || col < 0.0f || row >= static_cast<float>(geometry.rows()) ||
        col >= static_cast<float>(geometry.cols())) {
      ++outside;
      continue;
    }
    const int cell = static_cast<int>(row) * geometry.cols() + static_cast<int>(col);
    members[cell].push_back(index);
    heights[cell].push_back(g.z());
  }
  EXPECT_EQ(grid.pointsOutside(), outside);
  for (int cell = 0; cell < grid.size(); ++cell) {
    const auto range = grid.pointIndices(cell);
    const auto height_range = grid.pointHeights(cell);
    ASSERT_EQ(range.size(), members[cell].size()) << "cell " << cell;
    ASSERT_EQ(height_range.size(), members[cell].size()) << "cell " << cell;
    ASSERT_EQ(grid.pointCount(cell), static_cast<int>(members[cell].size()));
    EXPECT_TRUE(std::equal(range.begin(), range.end(), members[cell].begin())) << "cell " << cell;
    float max_height = -std::numeric_limits<float>::infinity();
    std::size_t i = 0;
    for (const float h : height_range) {
      EXPECT_NEAR(h, heights[cell][i++], 1e-6f);
      max_height = std::max(max_height, h);
    }
    if (members[cell].empty()) {
      EXPECT_TRUE(std::isnan(grid.height(cell)));
    }
    else {
      EXPECT_EQ(grid.height(cell), max_height);
    }
  }
}

TEST(TerrainGridBuilder, CompressedStorageMatchesBruteForceAssignment)
{
  std::mt19937 rng{42};
  const pcl_terrain::GroundPlane plane = pcl_terrain::GroundPlane::fromMounting(0.7f, 20.0f * deg, -5.0f * deg);
  const Eigen::Isometry3f ground_T_sensor = plane.groundFromSensor();
  // Points spread over and beyond the grid, in the sensor frame.
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(20000, 12.0f, rng);
  for (auto& p : *cloud)
    p.getVector3fMap() = p.getVector3fMap() - Eigen::Vector3f(2.0f, 6.0f, 6.5f);
  pcl_terrain_test::corruptPoints(*cloud, 0.05f, rng);
  const GridGeometry geometry{0.0f, 6.0f, -3.0f, 3.0f, 0.2f};
  const TerrainGrid grid = buildGrid(cloud, geometry, ground_T_sensor);
  pcl::Indices all(cloud->size());
  std::iota(all.begin(), all.end(), 0);
  expectMatchesBruteForce(grid, *cloud, all, ground_T_sensor, geometry);
  EXPECT_GT(grid.pointsOutside(), 1000u);
  EXPECT_LT(grid.pointsOutside(), cloud->size() - 1000u);

  // With setIndices (shuffled): only those points, by their index into the source cloud.
  auto subset = pcl::make_shared<pcl::Indices>(all.begin(), all.begin() + 7000);
  std::shuffle(subset->begin(), subset->end(), rng);
  Builder builder;
  builder.setGeometry(geometry);
  builder.setGroundTransform(ground_T_sensor);
  builder.setInputCloud(cloud);
  builder.setIndices(subset);
  TerrainGrid restricted;
  builder.compute(restricted);
  expectMatchesBruteForce(restricted, *cloud, *subset, ground_T_sensor, geometry);
  // The indices still address the whole source cloud.
  EXPECT_EQ(restricted.sourceCloudSize(), cloud->size());
}

TEST(TerrainGridBuilder, EmptyCloudGivesAGridOfEmptyCells)
{
  const TerrainGrid grid = emptyGrid({});
  EXPECT_EQ(grid.size(), 1600);
  EXPECT_EQ(grid.pointsOutside(), 0u);
  for (int cell = 0; cell < grid.size(); ++cell) {
    EXPECT_EQ(grid.pointCount(cell), 0);
    EXPECT_TRUE(grid.pointIndices(cell).empty());
    EXPECT_TRUE(std::isnan(grid.height(cell)));
    EXPECT_FALSE(grid.isObstacle(cell));
    EXPECT_FALSE(grid.isClassifiable(cell));
  }
}

TEST(TerrainGridBuilder, OutputIsFullyOverwritten)
{
  std::mt19937 rng{42};
  Cloud::Ptr first = pcl_terrain_test::randomClusteredCloud(3000, 8.0f, rng);
  Cloud::Ptr second = pcl_terrain_test::randomClusteredCloud(500, 4.0f, rng);
  const GridGeometry small{0.0f, 4.0f, 0.0f, 4.0f, 0.5f};
  Builder builder;
  builder.setInputCloud(first);
  TerrainGrid reused;
  builder.compute(reused);
  builder.setInputCloud(second);
  builder.setGeometry(small);
  builder.compute(reused);
  const TerrainGrid fresh = buildGrid(second, small);
  ASSERT_EQ(reused.size(), fresh.size());
  EXPECT_EQ(reused.pointsOutside(), fresh.pointsOutside());
  for (int cell = 0; cell < fresh.size(); ++cell) {
    ASSERT_EQ(reused.pointCount(cell), fresh.pointCount(cell));
    EXPECT_TRUE(std::equal(fresh.pointIndices(cell).begin(), fresh.pointIndices(cell).end(),
                           reused.pointIndices(cell).begin()));
    EXPECT_EQ(reused.isObstacle(cell), fresh.isObstacle(cell));
    EXPECT_EQ(reused.isClassifiable(cell), fresh.isClassifiable(cell));
  }
}

TEST(TerrainGridBuilder, SimulatedFrameHasObstacleCellsWhereTheBoxesStand)
{
  pcl_terrain::simulation::AngularScanOptions options;
  options.invalid_fraction = 0.0f;
  options.outlier_fraction = 0.0f;
  const auto scene = pcl_terrain::simulation::SyntheticScene::campusPatch();
  const auto frame = pcl_terrain::simulation::scanScene(scene, options);
  const TerrainGrid grid = buildGrid(pcl::make_shared<Cloud>(frame.cloud), {}, frame.ground_T_sensor);
  const int obstacle = static_cast<int>(scene.class_names.size());
  int checked = 0;
  for (int cell = 0; cell < grid.size(); ++cell) {
    bool high_obstacle_point = false, only_ground = grid.pointCount(cell) > 0;
    auto height = grid.pointHeights(cell).begin();
    for (const auto index : grid.pointIndices(cell)) {
      high_obstacle_point |= frame.labels[index] == obstacle && *height > 0.2f;
      only_ground &= frame.labels[index] != obstacle;
      ++height;
    }
    if (high_obstacle_point) {
      EXPECT_TRUE(grid.isObstacle(cell)) << "cell " << cell;
      ++checked;
    }
    if (only_ground) {
      EXPECT_FALSE(grid.isObstacle(cell)) << "cell " << cell << " has only ground points";
    }
  }
  EXPECT_GT(checked, 3);
}

// --- bad input and parameters -----------------------------------------------------------------------

// The message of the InvalidParameter a call throws.
template <typename Call>
std::string
invalidParameterMessage(Call call)
{
  return pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>(call);
}

TEST(TerrainGridBuilder, SettersRejectInvalidValuesNamingThem)
{
  Builder builder;
  const auto geometryError = [&](const GridGeometry& geometry) {
    return invalidParameterMessage([&] { builder.setGeometry(geometry); });
  };
  EXPECT_NE(geometryError({0.0f, 8.0f, -4.0f, 4.0f, 0.0f}).find("cell_size = 0; expected > 0"), std::string::npos);
  EXPECT_NE(geometryError({0.0f, 8.0f, -4.0f, 4.0f, -0.2f}).find("cell_size = -0.2"), std::string::npos);
  EXPECT_NE(geometryError({0.0f, 8.0f, -4.0f, 4.0f, nan}).find("cell_size = nan"), std::string::npos);
  EXPECT_NE(geometryError({8.0f, 8.0f, -4.0f, 4.0f, 0.2f}).find("x_max = 8; expected > 8"), std::string::npos);
  EXPECT_NE(geometryError({0.0f, 8.0f, 4.0f, -4.0f, 0.2f}).find("y_max = -4; expected > 4"), std::string::npos);
  EXPECT_NE(geometryError({0.0f, 1000.0f, -500.0f, 500.0f, 0.2f}).find("number of cells"), std::string::npos);
  EXPECT_NE(geometryError({0.0f, std::numeric_limits<float>::infinity(), -4.0f, 4.0f, 0.2f}).find("x_max = inf"),
            std::string::npos);
  const std::string obstacle = invalidParameterMessage([&] { builder.setObstacleHeight(-0.15f); });
  EXPECT_NE(obstacle.find("obstacle_height = -0.15; expected > 0"), std::string::npos) << obstacle;
  const std::string min_points = invalidParameterMessage([&] { builder.setMinPoints(0); });
  EXPECT_NE(min_points.find("min_points = 0; expected >= 1"), std::string::npos) << min_points;

  // The builder keeps its valid values.
  EXPECT_EQ(builder.getGeometry().cell_size, 0.2f);
  EXPECT_EQ(builder.getGeometry().x_max, 8.0f);
  EXPECT_EQ(builder.getObstacleHeight(), 0.15f);
  EXPECT_EQ(builder.getMinPoints(), 10);

  // validate() prefixes the field, as a config reader does.
  const std::string prefixed = invalidParameterMessage([] { GridGeometry{0.0f, 8.0f, -4.0f, 4.0f, 0.0f}.validate("grid."); });
  EXPECT_NE(prefixed.find("grid.cell_size = 0"), std::string::npos) << prefixed;
}

TEST(TerrainGridBuilder, ComputeWithoutInputCloudThrows)
{
  Builder builder;
  TerrainGrid grid;
  EXPECT_THROW(builder.compute(grid), pcl_terrain::InvalidParameter);
}

TEST(TerrainGridBuilder, PointXYZInstantiationBuildsTheSameGrid)
{
  std::mt19937 rng{42};
  Cloud::Ptr cloud = pcl_terrain_test::randomClusteredCloud(2000, 8.0f, rng);
  auto xyz = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *cloud)
    xyz->push_back({p.x, p.y, p.z - 1.0f});
  const TerrainGrid expected = buildGrid(cloud, {}, Eigen::Isometry3f(Eigen::Translation3f(0.0f, 0.0f, -1.0f)));
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZ> builder;
  builder.setInputCloud(xyz);
  TerrainGrid grid;
  builder.compute(grid);
  for (int cell = 0; cell < grid.size(); ++cell)
    EXPECT_EQ(grid.pointCount(cell), expected.pointCount(cell));
}

} // namespace
