// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>

#include <pcl_terrain/classification/fusion.h>

#include <gtest/gtest.h>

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
