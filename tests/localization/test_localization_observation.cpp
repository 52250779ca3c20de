// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/localization/localization_observation.h>

#include "error_message.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using pcl_terrain::InvalidInput;
using pcl_terrain::makeLocalizationObservation;
using pcl_terrain::no_class;
using pcl_terrain::TerrainGrid;
using pcl_terrain_test::errorMessage;
using pcl_terrain_test::makePoint;

/** A 0.6 m × 0.4 m grid with a low point in the cell at (0.1, 0.1) and a 0.5 m high one in the
 * cell at (0.3, −0.1). */
TerrainGrid
twoCellGrid()
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  cloud->push_back(makePoint(0.1f, 0.1f, 0.0f));
  cloud->push_back(makePoint(0.3f, -0.1f, 0.5f));
  pcl_terrain::GridGeometry geometry;
  geometry.x_min = 0.0f;
  geometry.x_max = 0.6f;
  geometry.y_min = -0.2f;
  geometry.y_max = 0.2f;
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setInputCloud(cloud);
  builder.setGeometry(geometry);
  builder.setMinPoints(1);
  TerrainGrid grid;
  builder.compute(grid);
  return grid;
}

TEST(MakeLocalizationObservation, LabelledAndObstacleCellsInTheRobotFrame)
{
  const TerrainGrid grid = twoCellGrid();
  const int low = grid.cellAt(0.1f, 0.1f), high = grid.cellAt(0.3f, -0.1f);
  ASSERT_TRUE(grid.isObstacle(high));
  std::vector<int> labels(static_cast<std::size_t>(grid.size()), no_class);
  labels[static_cast<std::size_t>(low)] = 2;
  labels[static_cast<std::size_t>(high)] = 1; // an obstacle: occupied, not terrain
  std::vector<int> objects(static_cast<std::size_t>(grid.size()), no_class);
  objects[static_cast<std::size_t>(high)] = 0;
  // Ground frame turned by 90° and 0.3 m ahead of the robot: (x, y) → (0.3 − y, x).
  const Eigen::Isometry3d robot_T_ground =
      Eigen::Translation3d(0.3, 0.0, -0.5) * Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ());
  const auto observation = makeLocalizationObservation(grid, labels, robot_T_ground, objects);
  ASSERT_EQ(observation.terrain_cells.cols(), 1);
  EXPECT_EQ(observation.terrain_labels, std::vector<int>{2});
  EXPECT_NEAR(observation.terrain_cells(0, 0), 0.2f, 1e-6f);
  EXPECT_NEAR(observation.terrain_cells(1, 0), 0.1f, 1e-6f);
  ASSERT_EQ(observation.occupied_cells.cols(), 1);
  EXPECT_NEAR(observation.occupied_cells(0, 0), 0.4f, 1e-6f);
  EXPECT_NEAR(observation.occupied_cells(1, 0), 0.3f, 1e-6f);
  ASSERT_EQ(observation.object_cells.cols(), 1);
  EXPECT_EQ(observation.object_labels, std::vector<int>{0});
}

TEST(MakeLocalizationObservation, LabelsOfAnotherSizeAreRefused)
{
  const TerrainGrid grid = twoCellGrid();
  EXPECT_EQ(errorMessage<InvalidInput>(
                [&] { makeLocalizationObservation(grid, std::vector<int>(2, 0), Eigen::Isometry3d::Identity()); }),
            "[pcl_terrain::makeLocalizationObservation] labels has 2 entries; expected one per grid cell (" +
                std::to_string(grid.size()) + ")");
}

} // namespace
