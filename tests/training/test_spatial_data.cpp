// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <scratch_directory.h>

#include <pcl_terrain/training/spatial_data.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using pcl_terrain_test::errorMessage;

const std::string campus_drive = std::string(PCL_TERRAIN_SAMPLES_DIR) + "/drives/campus_default";

TEST(SpatialData, TilesOfWholeGridsHoldEveryGridsSamples)
{
  pcl_terrain::training::SpatialDataOptions options;
  options.tile_cells = 0;
  std::vector<std::string> reported;
  const auto samples = pcl_terrain::training::loadSpatialSamples(
      {campus_drive}, {}, options, [&](const std::string& input, int count, const std::string& error) {
        EXPECT_TRUE(error.empty()) << error;
        EXPECT_GT(count, 0);
        reported.push_back(input);
      });
  EXPECT_EQ(reported, std::vector<std::string>{campus_drive});
  EXPECT_EQ(samples.failed, 0u);
  EXPECT_EQ(samples.rgb.size(), 0);
  // Oracle: every grid (group) with at least two samples is one tile of exactly its samples.
  std::map<int, int> per_group;
  for (const int group : samples.lidar.groups)
    ++per_group[group];
  std::size_t expected_tiles = 0, expected_cells = 0;
  for (const auto& [group, count] : per_group)
    if (count >= 2) {
      ++expected_tiles;
      expected_cells += static_cast<std::size_t>(count);
    }
  const auto tiles = pcl_terrain::training::spatialTiles(samples, {}, options, 0);
  ASSERT_EQ(tiles.size(), expected_tiles);
  std::size_t cells = 0;
  for (const auto& tile : tiles) {
    cells += static_cast<std::size_t>(tile.graph.size());
    EXPECT_EQ(tile.truth.size(), static_cast<std::size_t>(tile.graph.size()));
    EXPECT_EQ(tile.features.cols(), pcl_terrain::lidar_feature_count);
  }
  EXPECT_EQ(cells, expected_cells);
}

TEST(SpatialData, MeanRgbAppearanceReadsTheColoursOfTheSameClasses)
{
  pcl_terrain::training::SpatialDataOptions options;
  options.appearance = pcl_terrain::crf::Appearance::mean_rgb;
  const auto samples = pcl_terrain::training::loadSpatialSamples({campus_drive}, {}, options);
  EXPECT_GT(samples.rgb.size(), 0);
  EXPECT_EQ(samples.rgb.values.cols(), 3);
  EXPECT_EQ(samples.rgb.schema.class_names, samples.lidar.schema.class_names);
}

TEST(SpatialData, FailingInputIsCountedAndSkipped)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const fs::path bad = scratch.path() / "bad.csv";
  std::ofstream(bad) << "not,a,cell,table\n";
  std::vector<std::string> errors;
  const auto samples = pcl_terrain::training::loadSpatialSamples(
      {campus_drive, bad.string()}, {}, {}, [&](const std::string&, int, const std::string& error) {
        if (!error.empty())
          errors.push_back(error);
      });
  EXPECT_EQ(samples.failed, 1u);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("no column 'h_max'"), std::string::npos) << errors[0];
  EXPECT_GT(samples.lidar.size(), 0);
}

TEST(SpatialData, TilesInMetresAreRejected)
{
  pcl_terrain::training::TrainingDataOptions data;
  data.tile_size_m = 5.0f;
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>(
                [&] { pcl_terrain::training::loadSpatialSamples({campus_drive}, data, {}); })
                .find("tile_size_m = 5; expected 0: the CRF needs whole grids"),
            std::string::npos);
}

} // namespace
