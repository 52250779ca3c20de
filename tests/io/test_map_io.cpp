// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/io/map_io.h>

#include "error_message.h"
#include "file_text.h"
#include "scratch_directory.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>


namespace {

namespace fs = std::filesystem;
using pcl_terrain::InvalidInput;
using pcl_terrain::IoError;
using pcl_terrain::TerrainMap;
using pcl_terrain_test::errorMessage;

/** A 7 × 4 map at (−3.3, 12.1) with every layer filled, some cells without data; cell 5 is an
 * obstacle, cell 6 free ground. */
TerrainMap
filledMap(int size_x = 7, int size_y = 4)
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "grass", "gravel"};
  parameters.object_class_names = {"tree", "car"};
  parameters.frame_id = "odom";
  TerrainMap map(parameters, TerrainMap::Position(-3.3, 12.1), TerrainMap::Size(size_x, size_y));
  std::mt19937 rng{42};
  std::uniform_real_distribution<float> unit(0.01f, 1.0f);
  for (int cell = 0; cell < map.cellCount(); ++cell) {
    if (cell % 4 == 3)
      continue; // no data
    const float a = unit(rng), b = unit(rng), c = unit(rng);
    map.classProbabilities().col(cell) << a / (a + b + c), b / (a + b + c), c / (a + b + c);
    map.objectProbabilities().col(cell) << 0.3f, 0.7f;
    map.heights()[cell] = 0.01f * unit(rng);
    map.heightVariances()[cell] = 1e-4f * unit(rng);
    map.observations()[cell] = static_cast<std::uint32_t>(cell * 1000003u);
    map.stamps()[cell] = 1.7e9 + 0.125 * cell;
  }
  map.heights()[5] = 0.8f;
  return map;
}

bool
sameFloat(double a, double b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}

/** Each test saves into a directory of its own, which does not exist yet (saving creates it). */
class MapIo : public pcl_terrain_test::ScratchDirectoryTest {
protected:
  void
  SetUp() override
  {
    fs::remove(dir_);
  }
};

TEST_F(MapIo, SaveThenLoadIsExact)
{
  const TerrainMap saved = filledMap();
  pcl_terrain::io::MapSaveOptions options;
  options.config_yaml = "map:\n  resolution: 0.2\n";
  pcl_terrain::io::saveTerrainMap(saved, dir_.string(), options);
  const TerrainMap loaded = pcl_terrain::io::loadTerrainMap(dir_.string(), {"asphalt", "grass", "gravel"});
  ASSERT_TRUE((loaded.size() == saved.size()).all());
  EXPECT_EQ(loaded.origin(), saved.origin());
  EXPECT_EQ(loaded.resolution(), saved.resolution());
  EXPECT_EQ(loaded.parameters().class_names, saved.parameters().class_names);
  EXPECT_EQ(loaded.parameters().object_class_names, saved.parameters().object_class_names);
  EXPECT_EQ(loaded.parameters().frame_id, "odom");
  for (int cell = 0; cell < saved.cellCount(); ++cell) {
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(sameFloat(loaded.classProbabilities()(k, cell), saved.classProbabilities()(k, cell))) << cell;
    for (int k = 0; k < 2; ++k)
      EXPECT_TRUE(sameFloat(loaded.objectProbabilities()(k, cell), saved.objectProbabilities()(k, cell))) << cell;
    EXPECT_TRUE(sameFloat(loaded.heights()[cell], saved.heights()[cell])) << cell;
    EXPECT_TRUE(sameFloat(loaded.heightVariances()[cell], saved.heightVariances()[cell])) << cell;
    EXPECT_EQ(loaded.observations()[cell], saved.observations()[cell]) << cell;
    EXPECT_TRUE(sameFloat(loaded.stamps()[cell], saved.stamps()[cell])) << cell;
  }
  EXPECT_EQ(pcl_terrain::io::readMapConfig(dir_.string()), options.config_yaml);
}

TEST_F(MapIo, StoredPipelineConfigIsParsedOrAbsentOrNamesMapYaml)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  EXPECT_FALSE(pcl_terrain::io::readMapPipelineConfig(dir_.string()).has_value());
  pcl_terrain::io::MapSaveOptions options;
  options.config_yaml = "elevation:\n  obstacle_height: 0.25\n";
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string(), options);
  const auto config = pcl_terrain::io::readMapPipelineConfig(dir_.string());
  ASSERT_TRUE(config.has_value());
  EXPECT_FLOAT_EQ(config->elevation.obstacle_height, 0.25f);
  EXPECT_FLOAT_EQ(config->grid.geometry.cell_size, 0.2f); // the rest: the defaults
  options.config_yaml = "elevation:\n  obstacle_hieght: 0.25\n";
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string(), options);
  const std::string message =
      errorMessage<pcl_terrain::InvalidParameter>([&] { pcl_terrain::io::readMapPipelineConfig(dir_.string()); });
  EXPECT_NE(message.find(path("map.yaml")), std::string::npos) << message;
  EXPECT_NE(message.find("obstacle_hieght"), std::string::npos) << message;
}

TEST_F(MapIo, ImagesAndTheRosObstacleMapShowTheLayers)
{
  const TerrainMap map = filledMap();
  pcl_terrain::io::saveTerrainMap(map, dir_.string());
  const cv::Mat classes = cv::imread(path("classes.png"), cv::IMREAD_UNCHANGED);
  const cv::Mat elevation = cv::imread(path("elevation.png"), cv::IMREAD_UNCHANGED);
  const cv::Mat obstacles = cv::imread(path("obstacles.pgm"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(classes.size(), cv::Size(7, 4));
  ASSERT_EQ(elevation.size(), cv::Size(7, 4));
  ASSERT_EQ(obstacles.type(), CV_8UC1);
  // Cell c = (ix, iy) is pixel (row 3 − iy, col ix): north up.
  auto pixel = [](int cell) { return cv::Point(cell % 7, 3 - cell / 7); };
  EXPECT_EQ(obstacles.at<std::uint8_t>(pixel(5)), 0);   // h = 0.8 > τ: occupied
  EXPECT_EQ(obstacles.at<std::uint8_t>(pixel(6)), 254); // ground: free
  EXPECT_EQ(obstacles.at<std::uint8_t>(pixel(3)), 205); // no data: unknown
  EXPECT_EQ(classes.at<cv::Vec3b>(pixel(3)), cv::Vec3b(0, 0, 0));
  EXPECT_NE(classes.at<cv::Vec3b>(pixel(6)), cv::Vec3b(0, 0, 0));
  // Another TIFF reader (OpenCV's libtiff) sees the heights north-up, NaN where there is no data.
  const cv::Mat heights = cv::imread(path("height.tif"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(heights.type(), CV_32FC1);
  for (int cell = 0; cell < map.cellCount(); ++cell)
    EXPECT_TRUE(sameFloat(heights.at<float>(pixel(cell)), map.heights()[cell])) << cell;
  const YAML::Node ros = YAML::LoadFile(path("obstacles.yaml"));
  EXPECT_EQ(ros["image"].as<std::string>(), "obstacles.pgm");
  EXPECT_DOUBLE_EQ(ros["resolution"].as<double>(), 0.2);
  EXPECT_DOUBLE_EQ(ros["origin"][0].as<double>(), map.origin().x());
  EXPECT_DOUBLE_EQ(ros["origin"][1].as<double>(), map.origin().y());
  const YAML::Node meta = YAML::LoadFile(path("map.yaml"));
  EXPECT_EQ(meta["classes"][1]["name"].as<std::string>(), "grass");
  EXPECT_EQ(meta["layers"]["terrain"].as<std::string>(), "terrain.tif");
}

TEST_F(MapIo, MapImageDrawsTerrainColoursObstaclesRedAndScales)
{
  const TerrainMap map = filledMap();
  fs::create_directories(dir_);
  pcl_terrain::io::writeMapImage(map, path("map.png"), 0.15f, 3);
  const cv::Mat image = cv::imread(path("map.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(image.size(), cv::Size(21, 12));
  // Cell c = (ix, iy) covers pixels from (3 ix, 3 (3 − iy)): north up, 3 × 3 per cell.
  auto pixel = [](int cell, int dx, int dy) { return cv::Point(3 * (cell % 7) + dx, 3 * (3 - cell / 7) + dy); };
  const cv::Mat classes = [&] {
    pcl_terrain::io::saveTerrainMap(map, dir_.string());
    return cv::imread(path("classes.png"), cv::IMREAD_UNCHANGED);
  }();
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(image.at<cv::Vec3b>(pixel(5, d, 2 - d)), cv::Vec3b(0, 0, 255)); // h = 0.8 > τ: red
    EXPECT_EQ(image.at<cv::Vec3b>(pixel(3, d, d)), cv::Vec3b(0, 0, 0));       // no data: black
    EXPECT_EQ(image.at<cv::Vec3b>(pixel(6, d, d)), classes.at<cv::Vec3b>(cv::Point(6, 3)));
  }
  EXPECT_NE(errorMessage<pcl_terrain::InvalidParameter>([&] { pcl_terrain::io::writeMapImage(map, path("x.png"), 0.15f, 0); })
                .find("pixels_per_cell = 0; expected 1 to 16"),
            std::string::npos);
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::writeMapImage(map, path("none/x.png"), 0.15f); }).find("none/x.png"),
            std::string::npos);
}

TEST_F(MapIo, ClassListOfAnotherModelIsRefused)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  const std::string message =
      errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string(), {"asphalt", "gravel", "grass"}); });
  EXPECT_NE(message.find("the map's classes (asphalt grass gravel) differ from the model's (asphalt gravel grass)"), std::string::npos)
      << message;
}

TEST_F(MapIo, TruncatedLayerIsRefused)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  // Cut in the middle, the layer loses its tags or pixels; cut below its pixels' size, it cannot
  // hold them: refused before GDAL sees it.
  fs::resize_file(path("height.tif"), fs::file_size(path("height.tif")) / 2);
  std::string message = errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); });
  EXPECT_NE(message.find("height.tif: "), std::string::npos) << message;
  fs::resize_file(path("height.tif"), 100);
  message = errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); });
  EXPECT_NE(message.find("height.tif: truncated layer (100 bytes; 1 band(s) of 7 x 4 cells need 112)"), std::string::npos) << message;
}

TEST_F(MapIo, ASizeTheLayersCannotHoldIsRefusedBeforeTheMapIsAllocated)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  // A few edited lines of map.yaml: 8192 x 8192 cells (max_cells) of 1000 classes would be a
  // 268 GB map; the 7 x 4 layers show that it is not there.
  YAML::Node meta = YAML::LoadFile(path("map.yaml"));
  meta["size"][0] = 8192;
  meta["size"][1] = 8192;
  meta["classes"] = YAML::Node(YAML::NodeType::Sequence);
  for (int k = 0; k < 1000; ++k) {
    YAML::Node entry;
    entry["name"] = "c" + std::to_string(k);
    meta["classes"].push_back(entry);
  }
  std::ofstream(path("map.yaml"), std::ios::trunc) << meta;
  const std::string message = errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); });
  EXPECT_NE(message.find("terrain.tif: truncated layer ("), std::string::npos) << message;
  EXPECT_NE(message.find(" bytes; 1000 band(s) of 8192 x 8192 cells need 268435456000)"), std::string::npos) << message;
}

TEST_F(MapIo, CorruptLayerIsRefused)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  const auto size = fs::file_size(path("terrain.tif"));
  std::ofstream(path("terrain.tif"), std::ios::binary | std::ios::trunc) << std::string(size, 'x');
  const std::string message = errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); });
  EXPECT_NE(message.find("terrain.tif: corrupt layer, not a readable GeoTIFF"), std::string::npos) << message;
}

TEST_F(MapIo, LayerOfAnotherSizeIsRefused)
{
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  const fs::path other = dir_ / "other";
  pcl_terrain::io::saveTerrainMap(filledMap(4, 9), other.string());
  fs::copy_file(other / "stamps.tif", dir_ / "stamps.tif", fs::copy_options::overwrite_existing);
  const std::string message = errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); });
  EXPECT_NE(message.find("stamps.tif: layer of 4 x 9 cells and 1 band(s); expected 7 x 4 and 1 (map.yaml)"), std::string::npos)
      << message;
}

TEST_F(MapIo, BadMapYamlIsRefused)
{
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); }).find("map.yaml: cannot open YAML file"),
            std::string::npos);
  pcl_terrain::io::saveTerrainMap(filledMap(), dir_.string());
  const std::string text = pcl_terrain_test::fileText(path("map.yaml"));
  auto rewrite = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    std::ofstream(path("map.yaml"), std::ios::trunc) << changed;
  };
  rewrite("format_version: 1", "format_version: 7");
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); })
                .find("format_version 7 is not supported; expected 1"),
            std::string::npos);
  rewrite("size: [7, 4]", "size: [70000, 40000]");
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); })
                .find("size = 70000 x 40000 cells; expected at least 1 x 1 and at most max_cells = 67108864"),
            std::string::npos);
  rewrite("size: [7, 4]", "size: [7, 5]");
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); })
                .find("terrain.tif: layer of 7 x 4 cells and 3 band(s); expected 7 x 5 and 3 (map.yaml)"),
            std::string::npos);
  rewrite("resolution: 0.20000000000000001", "resolution: 0.25");
  EXPECT_NE(errorMessage<InvalidInput>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); }).find("layer placed elsewhere"),
            std::string::npos);
  fs::remove(path("height.tif"));
  fs::create_directory(path("height.tif"));
  std::ofstream(path("map.yaml"), std::ios::trunc) << text;
  EXPECT_NE(errorMessage<IoError>([&] { pcl_terrain::io::loadTerrainMap(dir_.string()); }).find("height.tif: cannot read map layer: is "),
            std::string::npos);
}

} // namespace
