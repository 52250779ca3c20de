// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/pipeline/frame_objects.h>

#include "test_clouds.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using pcl_terrain::no_class;

/** A box of `length` × `width` at (x, y), axis-aligned. */
pcl_terrain::UprightBox
box(float x, float y, float length, float width)
{
  pcl_terrain::UprightBox b;
  b.centre = Eigen::Vector2f(x, y);
  b.length_m = length;
  b.width_m = width;
  b.height_m = 0.5f;
  return b;
}

TEST(ObjectLabelsOfCells, CellsWhoseCentreAFootprintHoldsTakeTheMoreCertainObjectsClass)
{
  // A 1 m × 1 m grid of 0.2 m cells: centres x ∈ {0.1, …, 0.9}, y ∈ {−0.4, …, 0.4}.
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setGeometry({0.0f, 1.0f, -0.5f, 0.5f, 0.2f});
  builder.setInputCloud(pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>(1, 1, pcl_terrain_test::makePoint(0.1f, 0.0f, 0.0f)));
  pcl_terrain::TerrainGrid grid;
  builder.compute(grid);
  ASSERT_EQ(grid.size(), 25);

  pcl_terrain::ClassifiedObjects objects;
  // x ∈ [0.075, 0.525], y ∈ [−0.125, 0.125]: the centres (0.1, 0), (0.3, 0), (0.5, 0).
  objects.detected.features.boxes.push_back(box(0.3f, 0.0f, 0.45f, 0.25f));
  // x ∈ [0.35, 0.65], y ∈ [−0.05, 0.25]: (0.5, 0), more certain than the first, and (0.5, 0.2).
  objects.detected.features.boxes.push_back(box(0.5f, 0.1f, 0.3f, 0.3f));
  // x ∈ [0.75, 0.85], y ∈ [−0.35, −0.25]: no cell centre.
  objects.detected.features.boxes.push_back(box(0.8f, -0.3f, 0.1f, 0.1f));
  objects.probabilities.resize(3, 3);
  objects.probabilities << 0.3f, 0.6f, 0.1f, //
      0.9f, 0.05f, 0.05f,                    //
      0.2f, 0.3f, 0.5f;
  objects.classes = {1, 0, 2};

  const std::vector<int> labels = pcl_terrain::objectLabelsOfCells(grid, objects);
  ASSERT_EQ(labels.size(), 25u);
  std::vector<int> expected(25, no_class);
  expected[static_cast<std::size_t>(grid.cellAt(0.1f, 0.0f))] = 1;
  expected[static_cast<std::size_t>(grid.cellAt(0.3f, 0.0f))] = 1;
  expected[static_cast<std::size_t>(grid.cellAt(0.5f, 0.0f))] = 0;
  expected[static_cast<std::size_t>(grid.cellAt(0.5f, 0.2f))] = 0;
  EXPECT_EQ(labels, expected);
}

TEST(ObjectLabelsOfCells, NoObjectsLeaveEveryCellUnlabelled)
{
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  cloud->push_back(pcl_terrain_test::makePoint(1.0f, 0.0f, 0.0f));
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setInputCloud(cloud);
  pcl_terrain::TerrainGrid grid;
  builder.compute(grid);
  EXPECT_EQ(pcl_terrain::objectLabelsOfCells(grid, pcl_terrain::ClassifiedObjects()),
            std::vector<int>(static_cast<std::size_t>(grid.size()), no_class));
}

} // namespace
