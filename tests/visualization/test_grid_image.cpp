// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Bird's-eye grid images: where each cell lands and in which colour, on a grid small enough to
// place by hand.
#include <error_message.h>
#include <hand_grids.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/visualization/grid_image.h>

#include <gtest/gtest.h>

namespace {

using namespace pcl_terrain;

cv::Vec3b
bgrOf(const std::string& name, int index)
{
  const auto rgb = classColour(name, index);
  return {rgb[2], rgb[1], rgb[0]};
}

TEST(GridImage, ClassesDrawForwardUpAndLeftOnTheLeftUnderATitleAndAboveTheLegend)
{
  // 1 row × 3 columns of 1 m cells: cell 0 is at y = −1 (right), cell 2 at y = +1 (left).
  const TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f, 0.0f, 1.0f});
  GridImageOptions options;
  options.pixels_per_cell = 20;
  const std::vector<std::string> names{"asphalt", "grass"};
  const cv::Mat image = grid_image::classes(grid, {0, no_class, 1}, names, "truth", options);
  // 220 px wide at least; 24 px of title, one row of 20 px, two legend rows of 18 px and 6 px.
  ASSERT_EQ(image.cols, 220);
  ASSERT_EQ(image.rows, 24 + 20 + 2 * 18 + 6);
  // The 60 px of cells are centred: columns start at x = 80; cell c at x = 80 + (2 − c) · 20.
  const int y = 24 + 10;
  EXPECT_EQ(image.at<cv::Vec3b>(y, 80 + 2 * 20 + 10), bgrOf("asphalt", 0));
  EXPECT_EQ(image.at<cv::Vec3b>(y, 80 + 10), bgrOf("grass", 1));
  EXPECT_EQ(image.at<cv::Vec3b>(y, 80 + 20 + 10), cv::Vec3b(0, 0, 0)); // no class: background
  EXPECT_EQ(image.at<cv::Vec3b>(y, 20), cv::Vec3b(0, 0, 0));           // margin
  // The legend's swatches, one per class, at x ∈ [4, 16).
  EXPECT_EQ(image.at<cv::Vec3b>(24 + 20 + 4 + 8, 10), bgrOf("asphalt", 0));
  EXPECT_EQ(image.at<cv::Vec3b>(24 + 20 + 4 + 18 + 8, 10), bgrOf("grass", 1));
}

TEST(GridImage, ClassesOfTheWrongCountOrOutOfRangeAreRejected)
{
  const TerrainGrid grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidParameter>(
                [&] { grid_image::classes(grid, {0, 0}, {"asphalt"}, "t"); }),
            "[pcl_terrain::grid_image::classes] 2 cell classes for a grid of 3 cells");
  EXPECT_EQ(pcl_terrain_test::errorMessage<InvalidParameter>(
                [&] { grid_image::classes(grid, {0, 3, 0}, {"asphalt"}, "t"); }),
            "[pcl_terrain::grid_image::classes] cell 1 has class 3 of 1");
}

TEST(GridImage, PanelsAreJoinedOnTheTallestHeightWithAnEightPixelGapPaddedWithBlack)
{
  const cv::Mat a(10, 4, CV_8UC3, cv::Scalar(255, 0, 0)), b(6, 3, CV_8UC3, cv::Scalar(0, 255, 0));
  const cv::Mat joined = grid_image::composePanels({a, b});
  ASSERT_EQ(joined.size(), cv::Size(4 + 8 + 3 + 8, 10));
  EXPECT_EQ(joined.at<cv::Vec3b>(9, 0), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(joined.at<cv::Vec3b>(0, 6), cv::Vec3b(0, 0, 0));  // the gap
  EXPECT_EQ(joined.at<cv::Vec3b>(0, 13), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(joined.at<cv::Vec3b>(9, 13), cv::Vec3b(0, 0, 0)); // below the shorter panel
}

} // namespace
