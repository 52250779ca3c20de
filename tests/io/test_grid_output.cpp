// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <hand_grids.h>
#include <scratch_directory.h>

#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/grid_output.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using pcl_terrain::FeatureMatrix;
using pcl_terrain::no_class;
using GridCloud = pcl_terrain_test::ScratchDirectoryTest;

TEST(GridOutput, ProbabilityTableHasARowPerClassifiedCell)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  FeatureMatrix p(3, 2);
  p << 0.25f, 0.75f, 0.5f, 0.5f, 1.0f, 0.0f;
  EXPECT_EQ(pcl_terrain::io::probabilityTableCsv(grid, {1, no_class, 0}, p, {"asphalt", "grass"}, {}, FeatureMatrix()),
            "cell,row,col,x,y,predicted,p_asphalt,p_grass\n"
            "0,0,0,0.5,-1,grass,0.25,0.75\n"
            "2,0,2,0.5,1,asphalt,1,0\n");
}

TEST(GridOutput, ProbabilityTableWithTheCrfAddsItsClassAndProbabilities)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  FeatureMatrix p(3, 2), crf(3, 2);
  p << 0.25f, 0.75f, 0.5f, 0.5f, 1.0f, 0.0f;
  crf << 0.125f, 0.875f, 0.5f, 0.5f, 0.375f, 0.625f;
  EXPECT_EQ(pcl_terrain::io::probabilityTableCsv(grid, {1, no_class, 0}, p, {"asphalt", "grass"}, {1, no_class, 1}, crf),
            "cell,row,col,x,y,predicted,spatial,p_asphalt,p_grass,p_crf_asphalt,p_crf_grass\n"
            "0,0,0,0.5,-1,grass,grass,0.25,0.75,0.125,0.875\n"
            "2,0,2,0.5,1,asphalt,grass,1,0,0.375,0.625\n");
}

TEST(GridOutput, ProbabilityTableRejectsSizesOtherThanTheGrids)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({-1.0f});
  const FeatureMatrix p = FeatureMatrix::Zero(3, 2);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] {
              pcl_terrain::io::probabilityTableCsv(grid, {0, 0}, p, {"asphalt", "grass"}, {}, FeatureMatrix());
            }).find("2 cell classes and 3 x 2 probabilities; expected 3 and 3 x 2"),
            std::string::npos);
  EXPECT_NE(pcl_terrain_test::errorMessage<pcl_terrain::InvalidParameter>([&] {
              pcl_terrain::io::probabilityTableCsv(grid, {0, 0, 0}, p, {"asphalt", "grass"}, {0, 0, 0}, FeatureMatrix());
            }).find("3 CRF classes and 0 x 0 CRF probabilities; expected 3 and 3 x 2"),
            std::string::npos);
}

// Seven points, one of each fate: three in the cells 0, 1, 2 of the 1 m row, one kept but beyond
// the grid, one filtered as an outlier, one non-finite and one of intensity 0 (both invalid).
TEST_F(GridCloud, EachPointCarriesItsCellLabelAndStatus)
{
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (const float y : {-1.0f, 0.0f, 1.0f, 5.0f, 0.2f})
    cloud.push_back(pcl::PointXYZI(0.5f, y, 0.1f * y, 10.0f + y));
  cloud.push_back(pcl::PointXYZI(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 1.0f));
  cloud.push_back(pcl::PointXYZI(0.5f, 0.3f, 0.0f, 0.0f));
  const pcl::Indices kept{0, 1, 2, 3};
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setGeometry({0.0f, 1.0f, -1.5f, 1.5f, 1.0f});
  builder.setInputCloud(cloud.makeShared());
  builder.setIndices(pcl::make_shared<pcl::Indices>(kept));
  pcl_terrain::TerrainGrid grid;
  builder.compute(grid);

  const std::string file = path("grid.pcd");
  pcl_terrain::io::writeGridCloud(file, cloud, kept, grid, {4, 5, 6, 7, 8, 9, no_class});
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(file, blob), 0);
  std::vector<std::string> fields;
  for (const auto& field : blob.fields)
    fields.push_back(field.name);
  EXPECT_EQ(fields, (std::vector<std::string>{"x", "y", "z", "intensity", "cell", "label", "status"}));
  ASSERT_EQ(blob.width * blob.height, 7u);
  const std::vector<std::int32_t> cells{0, 1, 2, -1, -1, -1, -1}, labels{4, 5, 6, 7, 8, 9, -1};
  const std::vector<int> status{3, 3, 3, 2, 1, 0, 0};
  for (std::size_t i = 0; i < 7; ++i) {
    const std::uint8_t* point = blob.data.data() + i * blob.point_step;
    std::int32_t cell = 0, label = 0;
    float y = 0.0f;
    std::memcpy(&y, point + blob.fields[1].offset, 4);
    std::memcpy(&cell, point + blob.fields[4].offset, 4);
    std::memcpy(&label, point + blob.fields[5].offset, 4);
    EXPECT_EQ(cell, cells[i]) << "point " << i;
    EXPECT_EQ(label, labels[i]) << "point " << i;
    EXPECT_EQ(point[blob.fields[6].offset], status[i]) << "point " << i;
    if (i < 5) {
      EXPECT_FLOAT_EQ(y, cloud[i].y) << "point " << i;
    }
  }
}

TEST_F(GridCloud, WithoutLabelsEveryPointHasLabelMinusOne)
{
  const auto grid = pcl_terrain_test::rowOfThreeCells({0.0f});
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.push_back(pcl::PointXYZI(0.5f, 0.0f, 0.0f, 1.0f));
  pcl_terrain::io::writeGridCloud(path("grid.pcd"), cloud, {0}, grid, {});
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(path("grid.pcd"), blob), 0);
  std::int32_t label = 0;
  std::memcpy(&label, blob.data.data() + blob.fields[5].offset, 4);
  EXPECT_EQ(label, -1);
}

} // namespace
