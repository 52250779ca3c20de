// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/classification/evaluation.h>
#include <pcl_terrain/classification/fusion.h>

#include <gtest/gtest.h>

#include <random>

namespace {

using pcl_terrain::CellProbabilities;
using pcl_terrain::FusionMethod;
using pcl_terrain_test::errorMessage;

/** Four cells, two classes: cell 0 seen by both, 1 only by the LiDAR, 2 only by the camera, 3 by none. */
void
fourCells(CellProbabilities& scan, CellProbabilities& image)
{
  scan.values.resize(4, 2);
  scan.values << 0.8f, 0.2f, 0.6f, 0.4f, 0.5f, 0.5f, 0.5f, 0.5f;
  scan.seen = {true, true, false, false};
  image.values.resize(4, 2);
  image.values << 0.4f, 0.6f, 0.5f, 0.5f, 0.1f, 0.9f, 0.5f, 0.5f;
  image.seen = {true, false, true, false};
}

TEST(FuseCellProbabilities, WeightedSumFollowsEq411)
{
  CellProbabilities scan, image;
  fourCells(scan, image);
  const auto fused = pcl_terrain::fuseCellProbabilities(scan, image, FusionMethod::weighted_sum, 0.25f, 4, 2);
  EXPECT_FLOAT_EQ(fused.values(0, 0), 0.75f * 0.8f + 0.25f * 0.4f);
  EXPECT_FLOAT_EQ(fused.values(0, 1), 0.75f * 0.2f + 0.25f * 0.6f);
  EXPECT_FLOAT_EQ(fused.values(1, 0), 0.6f); // LiDAR only
  EXPECT_FLOAT_EQ(fused.values(2, 1), 0.9f); // camera only
  EXPECT_FLOAT_EQ(fused.values(3, 0), 0.5f); // none: 1/K
  EXPECT_EQ(fused.seen, (std::vector<bool>{true, true, true, false}));
}

TEST(FuseCellProbabilities, MaximumIsNormalized)
{
  CellProbabilities scan, image;
  fourCells(scan, image);
  const auto fused = pcl_terrain::fuseCellProbabilities(scan, image, FusionMethod::maximum, 0.5f, 4, 2);
  EXPECT_FLOAT_EQ(fused.values(0, 0), 0.8f / 1.4f);
  EXPECT_FLOAT_EQ(fused.values(0, 1), 0.6f / 1.4f);
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(fused.values.row(c).sum(), 1.0f, 1e-6f);
}

TEST(FuseCellProbabilities, NoSensorGivesUniformAndBadShapesAreRejected)
{
  const auto fused = pcl_terrain::fuseCellProbabilities({}, {}, FusionMethod::weighted_sum, 0.5f, 3, 4);
  EXPECT_TRUE((fused.values.array() == 0.25f).all());
  CellProbabilities scan, image;
  fourCells(scan, image);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidInput>(
                [&] { pcl_terrain::fuseCellProbabilities(scan, image, FusionMethod::maximum, 0.5f, 5, 2); })
                .find("scan has 4 × 2 values and 4 seen flags; expected 5 × 2"),
            std::string::npos);
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>(
                [&] { pcl_terrain::fuseCellProbabilities(scan, image, FusionMethod::weighted_sum, 1.5f, 4, 2); })
                .find("k = 1.5"),
            std::string::npos);
}

} // namespace

namespace {

/** Two grids × 20 cells, two classes; the LiDAR feature separates the classes, the camera's does not. */
void
twoSensors(int grids, pcl_terrain::SampleSet& lidar, pcl_terrain::SampleSet& image)
{
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto* set : {&lidar, &image}) {
    set->schema = {set == &lidar ? "lidar" : "ltp k=9", {"f"}, {"a", "b"}};
    set->values.resize(grids * 20, 1);
    for (int g = 0; g < grids; ++g)
      set->group_names.push_back("grid" + std::to_string(g));
    for (int i = 0; i < grids * 20; ++i) {
      const int label = (i / 2) % 2;
      set->values(i, 0) = set == &lidar ? static_cast<float>(label) + 0.1f * u(rng) : u(rng);
      set->labels.push_back(label);
      set->groups.push_back(i / 20);
      set->cells.push_back(i % 20);
    }
  }
}

TEST(CrossValidateFusion, LidarRescuesAnUninformativeCameraWherePresent)
{
  pcl_terrain::SampleSet lidar, image;
  twoSensors(6, lidar, image);
  pcl_terrain::RandomForestParameters parameters;
  parameters.tree_count = 20;
  const auto weighted = pcl_terrain::crossValidateFusion(lidar, image, 3, parameters, true, 0.4f);
  EXPECT_EQ(weighted.cells, 120);
  EXPECT_EQ(weighted.cells_with_lidar, 120);
  EXPECT_DOUBLE_EQ(weighted.lidar_only.classificationRate(), 1.0);
  // The camera forest is near chance; with k = 0.4 the confident LiDAR (p = 1) outweighs it.
  EXPECT_LT(weighted.image_only.classificationRate(), 0.8);
  EXPECT_GT(weighted.fused.classificationRate(), weighted.image_only.classificationRate());
  EXPECT_DOUBLE_EQ(weighted.fused.classificationRate(), 1.0);
  const auto camera_only = pcl_terrain::crossValidateFusion(lidar, image, 3, parameters, true, 1.0f);
  EXPECT_DOUBLE_EQ(camera_only.fused.classificationRate(), camera_only.image_only.classificationRate());
  image.schema.class_names = {"a", "c"};
  EXPECT_THROW(pcl_terrain::crossValidateFusion(lidar, image, 3, parameters, false, 0.5f), pcl_terrain::InvalidInput);
}

} // namespace
