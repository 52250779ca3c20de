// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/pipeline_config_io.h>

#include <error_message.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using pcl_terrain::InvalidParameter;
using pcl_terrain::PipelineConfig;
using pcl_terrain::io::parsePipelineConfig;
using pcl_terrain_test::errorMessage;

/** Expects parsing `yaml` to throw InvalidParameter whose message contains `expected`. */
void
expectRejected(const std::string& yaml, const std::string& expected)
{
  try {
    parsePipelineConfig(yaml, "test.yaml");
    FAIL() << "accepted: " << yaml;
  }
  catch (const InvalidParameter& e) {
    EXPECT_NE(e.message().find(expected), std::string::npos) << e.message();
  }
}

TEST(PipelineConfig, DefaultsAreTheDissertationsParameters)
{
  const PipelineConfig config;
  EXPECT_FLOAT_EQ(config.filter.radius, 0.15f);
  EXPECT_EQ(config.filter.min_neighbours, 3);
  EXPECT_FLOAT_EQ(config.ground.candidate_distance, 0.1f);
  EXPECT_FLOAT_EQ(config.ground.msac_distance, 0.1f);
  EXPECT_EQ(config.ground.max_iterations, 100);
  EXPECT_FLOAT_EQ(config.grid.geometry.cell_size, 0.2f);
  EXPECT_FLOAT_EQ(config.grid.obstacle_height, 0.15f);
  EXPECT_EQ(config.grid.min_points, 10);
  EXPECT_FALSE(config.ground.mounting.has_value());
}

TEST(PipelineConfig, EmptyDocumentGivesDefaults)
{
  const PipelineConfig config = parsePipelineConfig("", "empty.yaml");
  EXPECT_FLOAT_EQ(config.filter.radius, PipelineConfig().filter.radius);
}

TEST(PipelineConfig, ReadsEveryKindOfValueAndConvertsDegrees)
{
  const PipelineConfig config = parsePipelineConfig(
      "filter: {remove_zero_intensity: false, radius: 0.3, min_neighbours: 5}\n"
      "ground:\n  mounting: {height: 1.73, pitch_deg: 25}\n"
      "grid: {cell_size: 0.35, x_max: 6}\n",
      "test.yaml");
  EXPECT_FALSE(config.filter.remove_zero_intensity);
  EXPECT_FLOAT_EQ(config.filter.radius, 0.3f);
  EXPECT_EQ(config.filter.min_neighbours, 5);
  ASSERT_TRUE(config.ground.mounting.has_value());
  EXPECT_FLOAT_EQ(config.ground.mounting->height_m, 1.73f);
  EXPECT_NEAR(config.ground.mounting->pitch_rad, 25.0 * M_PI / 180.0, 1e-6);
  EXPECT_FLOAT_EQ(config.ground.mounting->roll_rad, 0.0f);
  EXPECT_FLOAT_EQ(config.grid.geometry.cell_size, 0.35f);
  EXPECT_FLOAT_EQ(config.grid.geometry.x_max, 6.0f);
}

TEST(PipelineConfig, YamlRoundTripKeepsEveryValue)
{
  PipelineConfig config;
  config.filter.radius = 0.25f;
  config.ground.max_average_count = 50;
  config.ground.mounting = pcl_terrain::SensorMounting{0.6f, 0.4f, -0.05f};
  config.grid.geometry.y_min = -2.5f;
  config.grid.min_points = 7;
  const PipelineConfig back =
      parsePipelineConfig(pcl_terrain::io::pipelineConfigToYaml(config), "round-trip.yaml");
  EXPECT_FLOAT_EQ(back.filter.radius, 0.25f);
  EXPECT_EQ(back.ground.max_average_count, 50);
  ASSERT_TRUE(back.ground.mounting.has_value());
  EXPECT_NEAR(back.ground.mounting->pitch_rad, 0.4f, 1e-6);
  EXPECT_NEAR(back.ground.mounting->roll_rad, -0.05f, 1e-6);
  EXPECT_FLOAT_EQ(back.grid.geometry.y_min, -2.5f);
  EXPECT_EQ(back.grid.min_points, 7);
}

TEST(PipelineConfig, ShippedConfigsParse)
{
  for (const char* name : {"semantickitti.yaml", "rellis3d.yaml", "fx6_dataset2.yaml"})
    EXPECT_NO_THROW(pcl_terrain::io::loadPipelineConfig(std::string(PCL_TERRAIN_SAMPLES_DIR) + "/config/" + name))
        << name;
}

TEST(PipelineConfig, UnknownKeyNamesLineAndKnownKeys)
{
  expectRejected("grid:\n  cell_size: 0.2\n  cellsize: 0.3\n", "test.yaml:3: unknown key 'grid.cellsize'; known keys here:");
  expectRejected("colour: red\n", "test.yaml:1: unknown key 'colour'");
}

TEST(PipelineConfig, WrongTypesNameLineAndKey)
{
  expectRejected("filter:\n  radius: wide\n", "test.yaml:2: filter.radius: expected a number, got 'wide'");
  expectRejected("filter:\n  min_neighbours: 2.5\n", "test.yaml:2: filter.min_neighbours: expected an integer");
  expectRejected("filter:\n  remove_zero_intensity: maybe\n", "filter.remove_zero_intensity: expected true or false");
  expectRejected("filter:\n  radius: [1, 2]\n", "test.yaml:2: filter.radius: expected a single value");
  expectRejected("filter: 3\n", "test.yaml:1: filter: expected a mapping of keys");
}

TEST(PipelineConfig, OutOfRangeValuesNameTheLineThatSetThem)
{
  expectRejected("filter:\n  radius: 0\n", "test.yaml:2: [pcl_terrain::FilterStageParameters] filter.radius = 0; expected > 0");
  expectRejected("ground:\n  min_candidate_fraction: 1.5\n", "test.yaml:2: [pcl_terrain::GroundPlaneTrackerParameters] "
                                                              "ground.min_candidate_fraction = 1.5; expected in [0, 1]");
  expectRejected("ground:\n  mounting:\n    height: -1\n", "test.yaml:3:");
  expectRejected("grid:\n  x_min: 5\n  x_max: 2\n", "test.yaml:3: [pcl_terrain::GridGeometry] grid.x_max = 2; expected > 5");
  expectRejected("grid:\n  min_points: 0\n", "grid.min_points = 0; expected >= 1");
}

TEST(PipelineConfig, SyntaxErrorNamesLine)
{
  expectRejected("filter:\n  radius: 0.1\n bad indentation: [\n", "test.yaml:3: YAML syntax error");
}

TEST(PipelineConfig, MissingFileIsAnIoError)
{
  EXPECT_THROW(pcl_terrain::io::loadPipelineConfig("/nonexistent/config.yaml"), pcl_terrain::IoError);
}

TEST(PipelineConfig, CellSizeThatLeavesNoRowsNamesTheLine)
{
  // It passed validation and then divided by zero sizing the grid images (issue 15).
  expectRejected("grid:\n  cell_size: 100000\n",
                 "test.yaml:2: [pcl_terrain::GridGeometry] grid.cell_size = 100000 leaves 0 rows x 0 columns over x "
                 "in [0, 8], y in [-4, 4]; expected a cell size up to the extent");
}

TEST(PipelineConfig, MaxIterationsHasAnUpperBound)
{
  expectRejected("ground:\n  max_iterations: 2000000000\n",
                 "test.yaml:2: [pcl_terrain::GroundPlaneTrackerParameters] ground.max_iterations = 2000000000; "
                 "expected in [1, 10000]");
}

TEST(PipelineConfig, NumbersBeyondTheTypesRangeSaySo)
{
  expectRejected("filter:\n  radius: 1e308\n",
                 "test.yaml:2: filter.radius: expected a number within ±3.4e38 (32-bit float), got '1e308'");
  expectRejected("filter:\n  min_neighbours: 99999999999\n",
                 "test.yaml:2: filter.min_neighbours: expected an integer within ±2147483647, got '99999999999'");
}

TEST(PipelineConfig, DeepNestingNamesTheDepth)
{
  expectRejected("filter: " + std::string(5000, '[') + std::string(5000, ']') + "\n",
                 "test.yaml:1: nested deeper than 499 levels; expected a config of a few levels");
}

TEST(PipelineConfig, KeyThatIsAListOrAMappingNamesTheLine)
{
  // yaml-cpp's "bad conversion" escaped (fuzz_pipeline_config, corpus pipeline_config/key_that_is_a_list).
  expectRejected("grid:\n  [3, 4]: 1\n", "test.yaml:2: a key of grid is a list or a mapping; expected a name");
  expectRejected("? {a: 1}\n: 2\n", "test.yaml:1: a key of the config is a list or a mapping; expected a name");
}

TEST(PipelineConfig, FolderOrDeviceAsConfigIsAnIoErrorNamingIt)
{
  const std::string folder = std::filesystem::temp_directory_path().string();
  const std::string message = errorMessage<pcl_terrain::IoError>([&] { pcl_terrain::io::loadPipelineConfig(folder); });
  EXPECT_EQ(message, folder + ": cannot read the config file: is a directory; expected a regular file");
  EXPECT_EQ(errorMessage<pcl_terrain::IoError>([] { pcl_terrain::io::loadPipelineConfig("/dev/zero"); }),
            "/dev/zero: cannot read the config file: is a character device; expected a regular file");
}

} // namespace
