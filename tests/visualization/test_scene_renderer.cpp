// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
// Off-screen renders checked pixel by pixel against where the camera model puts each part.

#include <error_message.h>

#include <pcl_terrain/grid/terrain_grid_builder.h>
#include <pcl_terrain/mapping/terrain_map.h>
#include <pcl_terrain/objects/object_classifier.h>
#include <pcl_terrain/visualization/scene_renderer.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace {

using pcl_terrain::InvalidParameter;
using pcl_terrain::Rgb;
using pcl_terrain::Scene;
using pcl_terrain::SceneRenderer;
using pcl_terrain::SceneRendererParameters;
using pcl_terrain::Viewpoint;
using pcl_terrain_test::errorMessage;

const std::vector<std::string> classes{"asphalt", "cobblestones", "grass", "gravel", "tiles", "obstacle"};
constexpr int side = 400;
constexpr double half_height_m = 2.5; // top-down: 80 pixels per metre
constexpr double pixels_per_m = side / (2.0 * half_height_m);

Rgb
pixel(const cv::Mat& bgr, int u, int v)
{
  const auto p = bgr.at<cv::Vec3b>(v, u);
  return {p[2], p[1], p[0]};
}

::testing::AssertionResult
near(const Rgb& actual, const Rgb& expected, int tolerance = 6)
{
  for (int i = 0; i < 3; ++i)
    if (std::abs(actual[i] - expected[i]) > tolerance)
      return ::testing::AssertionFailure() << "pixel (" << int(actual[0]) << ", " << int(actual[1]) << ", "
                                           << int(actual[2]) << "), expected (" << int(expected[0]) << ", "
                                           << int(expected[1]) << ", " << int(expected[2]) << ")";
  return ::testing::AssertionSuccess();
}

/** Top-down view centred 2 m ahead of the robot at the origin: the pixel of world (x, y). */
cv::Point
topDownPixel(double x, double y)
{
  return {static_cast<int>(std::floor(side / 2.0 - y * pixels_per_m)),
          static_cast<int>(std::floor(side / 2.0 - (x - 2.0) * pixels_per_m))};
}

class SceneRendererTest : public ::testing::Test {
protected:
  void
  SetUp() override
  {
    ::unsetenv("DISPLAY"); // headless: the renderer must start its own Xvfb
    SceneRendererParameters parameters;
    parameters.width = side;
    parameters.height = side;
    parameters.look_ahead_m = 2.0;
    parameters.top_down_half_height_m = half_height_m;
    renderer_ = std::make_unique<SceneRenderer>(parameters);
  }

  /** A grid of 0.5 m cells over x ∈ [0, 4), y ∈ [−2, 2), ground frame = sensor frame = world,
   * 12 points in each cell listed in `heights` (cell index → height of its points). */
  static pcl_terrain::TerrainGrid
  grid(const std::map<int, float>& heights)
  {
    pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
    builder.setGeometry({0.0f, 4.0f, -2.0f, 2.0f, 0.5f});
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
    for (const auto& [cell, height] : heights) {
      const int row = cell / 8, col = cell % 8;
      for (int i = 0; i < 12; ++i) {
        pcl::PointXYZI p;
        p.x = 0.5f * row + 0.05f + 0.03f * i;
        p.y = -2.0f + 0.5f * col + 0.05f + 0.03f * i;
        p.z = height;
        p.intensity = 100.0f;
        cloud->push_back(p);
      }
    }
    builder.setInputCloud(cloud);
    builder.setGroundTransform(Eigen::Isometry3f::Identity());
    pcl_terrain::TerrainGrid result;
    builder.compute(result);
    return result;
  }

  std::unique_ptr<SceneRenderer> renderer_;
};

TEST_F(SceneRendererTest, TopDownViewPutsEachCellsClassColourOverTheCell)
{
  std::map<int, float> heights;
  std::vector<int> cell_classes(64, pcl_terrain::no_class);
  for (int cell = 0; cell < 64; ++cell) {
    heights[cell] = 0.0f;
    // Quadrants: near right asphalt, near left cobblestones, far right grass, far left gravel.
    cell_classes[cell] = (cell / 8 >= 4 ? 2 : 0) + (cell % 8 >= 4 ? 1 : 0);
  }
  heights[3 * 8 + 2] = 0.6f; // an obstacle cell, x ∈ [1.5, 2), y ∈ [−1, −0.5)
  Scene scene;
  scene.class_names = classes;
  scene.grid = pcl_terrain::SceneGrid{grid(heights), Eigen::Isometry3f::Identity(), cell_classes};
  const cv::Mat image = renderer_->render(scene, Viewpoint::top_down);
  ASSERT_EQ(image.cols, side);
  ASSERT_EQ(image.rows, side);

  for (int cell = 0; cell < 64; ++cell) {
    const double x = 0.5 * (cell / 8) + 0.25, y = -2.0 + 0.5 * (cell % 8) + 0.25;
    const cv::Point uv = topDownPixel(x, y);
    const Rgb expected = cell == 3 * 8 + 2 ? pcl_terrain::classColour("obstacle", 5)
                                           : pcl_terrain::classColour(classes[cell_classes[cell]], cell_classes[cell]);
    EXPECT_TRUE(near(pixel(image, uv.x, uv.y), expected)) << "cell " << cell << " at " << uv;
  }
  // Forward is up and left is left: the far left quadrant (gravel) is the image's top left.
  EXPECT_TRUE(near(pixel(image, side / 2 - 130, side / 2 - 130), pcl_terrain::classColour("gravel", 3)));
  // Outside the grid (behind the robot): background.
  EXPECT_TRUE(near(pixel(image, side / 2, side - 5), {26, 26, 31}));
}

TEST_F(SceneRendererTest, SensorViewShowsARaisedObstacleWhereThePinholeModelProjectsIt)
{
  // Obstacle cell x ∈ [4.5, 5), y ∈ [1, 1.5) of height 1.5 m; the sensor 1 m above the ground
  // looks along x. Its near face (x = 4.5) spans y ∈ [1, 1.5], z ∈ [0.02, 1.52].
  pcl_terrain::TerrainGridBuilder<pcl::PointXYZI> builder;
  builder.setGeometry({0.0f, 8.0f, -4.0f, 4.0f, 0.5f});
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  for (int i = 0; i < 12; ++i) {
    pcl::PointXYZI p;
    p.x = 4.6f + 0.02f * i;
    p.y = 1.1f + 0.02f * i;
    p.z = i == 0 ? 1.5f : 0.5f;
    cloud->push_back(p);
  }
  builder.setInputCloud(cloud);
  Scene scene;
  scene.class_names = classes;
  scene.grid = pcl_terrain::SceneGrid{};
  builder.compute(scene.grid->grid);
  ASSERT_TRUE(scene.grid->grid.isObstacle(scene.grid->grid.cellAt(4.7f, 1.2f)));
  scene.world_T_sensor = Eigen::Translation3d(0.0, 0.0, 1.0) * Eigen::Isometry3d::Identity();
  const cv::Mat image = renderer_->render(scene, Viewpoint::sensor);

  // Vertical field of view 60°: f = (H/2) / tan 30°; u = W/2 − f·y/x, v = H/2 − f·(z − 1)/x.
  const double f = 0.5 * side / std::tan(30.0 * M_PI / 180.0);
  const auto project = [&](double x, double y, double z) {
    return cv::Point(static_cast<int>(side / 2.0 - f * y / x), static_cast<int>(side / 2.0 - f * (z - 1.0) / x));
  };
  const Rgb red = pcl_terrain::classColour("obstacle", 5);
  for (const double y : {1.1, 1.25, 1.4})
    for (const double z : {0.2, 0.8, 1.4}) {
      const cv::Point uv = project(4.5, y, z);
      EXPECT_TRUE(near(pixel(image, uv.x, uv.y), red)) << "y = " << y << ", z = " << z << " at " << uv;
    }
  // Mirrored to the right (y < 0) there is nothing: background.
  const cv::Point mirrored = project(4.5, -1.25, 0.8);
  EXPECT_TRUE(near(pixel(image, mirrored.x, mirrored.y), {26, 26, 31}));
}

TEST_F(SceneRendererTest, LegendSquaresShowTheClassColoursInOrder)
{
  Scene scene;
  scene.title = "frame 0  t = 0.00 s";
  scene.legend = pcl_terrain::scene::classLegend(classes);
  const cv::Mat image = renderer_->render(scene, Viewpoint::follow);
  // Down the column through the squares' centres, below the title line (30 px): one run of
  // exactly one colour per square, the dark shaded band between them.
  std::vector<Rgb> runs;
  for (int v = 30; v < image.rows; ++v) {
    const Rgb colour = pixel(image, 15, v);
    const bool dark = colour[0] < 40 && colour[1] < 40 && colour[2] < 40;
    if (!dark && pixel(image, 15, v - 1) != colour)
      runs.push_back(colour);
  }
  ASSERT_EQ(runs.size(), classes.size());
  for (std::size_t i = 0; i < classes.size(); ++i)
    EXPECT_TRUE(near(runs[i], pcl_terrain::classColour(classes[i], static_cast<int>(i)), 1)) << classes[i];
}

TEST_F(SceneRendererTest, TopDownMapShowsRowZeroNorthAndEachCellsClass)
{
  // 4 × 4 cells of 1 m over x ∈ [0, 4), y ∈ [−2, 2); row 0 is the north edge (y ∈ [1, 2)).
  auto map = std::make_shared<pcl_terrain::SceneMap>();
  map->resolution_m = 1.0;
  map->origin_m = {0.0, -2.0};
  map->classes.resize(4, 4);
  map->elevation_m.setConstant(4, 4, std::numeric_limits<float>::quiet_NaN());
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      map->classes(row, col) = (row + col) % 5;
  Scene scene;
  scene.class_names = classes;
  scene.map = map;
  const cv::Mat image = renderer_->render(scene, Viewpoint::top_down);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) {
      const int c = (row + col) % 5;
      const cv::Point uv = topDownPixel(col + 0.5, 2.0 - row - 0.5);
      EXPECT_TRUE(near(pixel(image, uv.x, uv.y), pcl_terrain::classColour(classes[c], c)))
          << "row " << row << ", col " << col << " at " << uv;
    }
}

/** A TerrainMap of 4 × 4 cells of 1 m over x ∈ [0, 4), y ∈ [−2, 2): cell (ix, iy) has class
 * (ix + 2·iy) % 5 at p = 0.6 (the others 0.1) and height 0, except cell (1, 2), 0.5 m high, and
 * cell (3, 0), never observed. */
pcl_terrain::TerrainMap
knownTerrainMap()
{
  pcl_terrain::TerrainMapParameters parameters;
  parameters.class_names = {"asphalt", "cobblestones", "grass", "gravel", "tiles"};
  parameters.resolution = 1.0;
  pcl_terrain::TerrainMap map(parameters, {0.0, -2.0}, {4, 4});
  for (auto it = map.begin(); it != map.end(); ++it) {
    const int cell = it.linearIndex();
    if ((*it == pcl_terrain::TerrainMap::Index(3, 0)).all())
      continue;
    map.classProbabilities().col(cell).setConstant(0.1f);
    map.classProbabilities()((it->x() + 2 * it->y()) % 5, cell) = 0.6f;
    map.observations()(cell) = 1;
    map.heights()(cell) = (*it == pcl_terrain::TerrainMap::Index(1, 2)).all() ? 0.5f : 0.0f;
  }
  return map;
}

TEST(SceneLayers, MapFromTerrainMapPutsRowZeroNorthAndMarksObstacleCells)
{
  const pcl_terrain::TerrainMap map = knownTerrainMap();
  const pcl_terrain::SceneMap scene_map = pcl_terrain::scene::mapFromTerrainMap(map, 0.15f);
  ASSERT_EQ(scene_map.classes.rows(), 4);
  ASSERT_EQ(scene_map.classes.cols(), 4);
  EXPECT_EQ(scene_map.origin_m, Eigen::Vector2d(0.0, -2.0));
  EXPECT_EQ(scene_map.resolution_m, 1.0);
  // Cell (ix, iy) is at row 3 − iy, column ix.
  EXPECT_EQ(scene_map.classes(3, 0), 0);
  EXPECT_EQ(scene_map.classes(2, 1), 3);
  EXPECT_EQ(scene_map.classes(1, 1), 5); // 0.5 m > τ: the obstacle index K
  EXPECT_FLOAT_EQ(scene_map.elevation_m(1, 1), 0.5f);
  EXPECT_EQ(scene_map.classes(3, 3), pcl_terrain::no_class);
  EXPECT_TRUE(std::isnan(scene_map.elevation_m(3, 3)));
  const auto names = pcl_terrain::scene::mapClassNames(map);
  ASSERT_EQ(names.size(), 6u);
  EXPECT_EQ(names.back(), "obstacle");
  // τ above the raised cell: it keeps its class.
  EXPECT_EQ(pcl_terrain::scene::mapFromTerrainMap(map, 0.6f).classes(1, 1), (1 + 2 * 2) % 5);
  EXPECT_EQ(errorMessage<InvalidParameter>(
                [&] { pcl_terrain::scene::mapFromTerrainMap(map, std::numeric_limits<float>::quiet_NaN()); }),
            "[pcl_terrain::scene::mapFromTerrainMap] obstacle_height_m = nan; expected a finite height");
}

TEST(SceneLayers, WholeMapStandsTheRobotAtTheCentreFacingNorthAndFramesAllOfIt)
{
  const pcl_terrain::TerrainMap map = knownTerrainMap();
  const Scene scene = pcl_terrain::scene::wholeMap(map, 0.15f, "campus");
  EXPECT_EQ(scene.class_names, pcl_terrain::scene::mapClassNames(map));
  ASSERT_TRUE(scene.map);
  EXPECT_EQ(scene.map->classes(1, 1), 5); // the obstacle cell, as mapFromTerrainMap() gives it
  EXPECT_EQ(scene.legend.size(), scene.class_names.size());
  EXPECT_TRUE(scene.world_T_robot.translation().isApprox(Eigen::Vector3d(2.0, 0.0, 0.0)));
  EXPECT_TRUE(scene.world_T_robot.linear().col(0).isApprox(Eigen::Vector3d::UnitY())); // heading north
  EXPECT_EQ(scene.title, "campus  map 4 x 4 cells of 1.0 m  (4.0 x 4.0 m)");

  SceneRendererParameters parameters;
  parameters.width = 400;
  parameters.height = 300;
  const SceneRendererParameters framed = pcl_terrain::wholeMapFraming(map, parameters);
  EXPECT_EQ(framed.look_ahead_m, 0.0);
  EXPECT_DOUBLE_EQ(framed.top_down_half_height_m, 0.55 * 4.0); // the 4 m side, taller than 4 m / (4 / 3)
  EXPECT_DOUBLE_EQ(framed.follow_distance_m, 0.6 * 4.0);
  EXPECT_EQ(framed.width, 400);
}

TEST(SceneRendererWholeMap, TopViewCentresTheMapNorthUp)
{
  ::unsetenv("DISPLAY");
  const pcl_terrain::TerrainMap map = knownTerrainMap();
  // A portrait view: the map's width sets the scale, the title and legend band above it stays clear.
  SceneRendererParameters parameters;
  parameters.width = 400;
  parameters.height = 600;
  const SceneRendererParameters framed = pcl_terrain::wholeMapFraming(map, parameters);
  EXPECT_DOUBLE_EQ(framed.top_down_half_height_m, 0.55 * 4.0 / (400.0 / 600.0));
  SceneRenderer renderer(framed);
  const Scene scene = pcl_terrain::scene::wholeMap(map, 0.15f, "campus");
  const cv::Mat image = renderer.render(scene, Viewpoint::top_down);
  // Orthographic, north up, centred on the robot at (2, 0): u = W/2 + (x − 2) k, v = H/2 − y k.
  const double k = 600 / (2.0 * framed.top_down_half_height_m);
  for (const auto& [ix, iy] : {std::pair{0, 0}, std::pair{3, 1}, std::pair{1, 2}, std::pair{2, 2}}) {
    const int c = ix == 1 && iy == 2 ? 5 : (ix + 2 * iy) % 5;
    const double x = ix + 0.5, y = -2.0 + iy + 0.5;
    const int u = static_cast<int>(200 + (x - 2.0) * k), v = static_cast<int>(300 - y * k);
    EXPECT_TRUE(near(pixel(image, u, v), pcl_terrain::classColour(scene.class_names[c], c)))
        << "cell (" << ix << ", " << iy << ") at (" << u << ", " << v << ")";
  }
}

TEST_F(SceneRendererTest, TopDownTerrainMapShowsEachCellsMostProbableClassAndTheObstacleRed)
{
  const pcl_terrain::TerrainMap map = knownTerrainMap();
  Scene scene;
  scene.class_names = pcl_terrain::scene::mapClassNames(map);
  scene.map = std::make_shared<const pcl_terrain::SceneMap>(pcl_terrain::scene::mapFromTerrainMap(map, 0.15f));
  const cv::Mat image = renderer_->render(scene, Viewpoint::top_down);
  for (int iy = 0; iy < 4; ++iy)
    for (int ix = 0; ix < 4; ++ix) {
      if (ix == 3 && iy == 0)
        continue;
      const bool obstacle = ix == 1 && iy == 2;
      const int c = obstacle ? 5 : (ix + 2 * iy) % 5;
      // The middle of the cell: the surface between cell centres slopes only near the edges.
      const cv::Point uv = topDownPixel(ix + 0.5, -2.0 + iy + 0.5);
      EXPECT_TRUE(near(pixel(image, uv.x, uv.y), pcl_terrain::classColour(scene.class_names[c], c)))
          << "cell (" << ix << ", " << iy << ") at " << uv;
    }
}

TEST_F(SceneRendererTest, TopDownMapKeepsEveryCellsClassWhenItsMeshIsCoarser)
{
  // 1000 × 500 cells of 5 mm: the mesh spans 4 × 4 cells per quad, the texture one texel per cell.
  // Stripes of 20 cells (10 cm) across x alternate between grass and tiles, one cell of gravel
  // marks x ∈ [2.5, 2.505), y ∈ [0.5, 0.505).
  auto map = std::make_shared<pcl_terrain::SceneMap>();
  map->resolution_m = 0.005;
  map->origin_m = {0.0, -1.25};
  map->classes.resize(500, 1000);
  for (int row = 0; row < 500; ++row)
    for (int col = 0; col < 1000; ++col)
      map->classes(row, col) = (col / 20) % 2 == 0 ? 2 : 4;
  const int gravel_row = 500 - 1 - static_cast<int>((0.5 + 1.25) / 0.005 + 0.5);
  map->classes(gravel_row, 500) = 3;
  Scene scene;
  scene.class_names = classes;
  scene.map = map;
  SceneRendererParameters parameters = renderer_->parameters();
  parameters.top_down_half_height_m = 0.05; // 4000 pixels per metre: a cell is 20 pixels
  parameters.look_ahead_m = 2.5025;
  parameters.width = 64;
  parameters.height = 64;
  SceneRenderer renderer(parameters);
  scene.world_T_robot = Eigen::Translation3d(0.0, 0.5025, 0.0) * Eigen::Isometry3d::Identity();
  const cv::Mat image = renderer.render(scene, Viewpoint::top_down);
  // The gravel cell fills the 20 × 20 pixels around the centre; its neighbours along x lie in the
  // same tiles stripe (columns 500–519), the stripe before (480–499) is grass.
  EXPECT_TRUE(near(pixel(image, 32, 32), pcl_terrain::classColour("gravel", 3)));
  EXPECT_TRUE(near(pixel(image, 32, 32 - 20), pcl_terrain::classColour("tiles", 4)));
  EXPECT_TRUE(near(pixel(image, 32, 32 + 20), pcl_terrain::classColour("grass", 2)));
}

TEST_F(SceneRendererTest, MapElevationRaisesTheSurfaceInTheSensorView)
{
  // A flat grass map with one raised tiles block 4–5 m ahead: seen from 0.5 m above the ground,
  // the block's face hides the ground behind it at the height of the sensor.
  auto map = std::make_shared<pcl_terrain::SceneMap>();
  map->resolution_m = 0.25;
  map->origin_m = {0.0, -2.0};
  map->classes.setConstant(16, 40, 2);
  map->elevation_m.setZero(16, 40);
  for (int row = 0; row < 16; ++row)
    for (int col = 16; col < 20; ++col) {
      map->classes(row, col) = 4;
      map->elevation_m(row, col) = 1.0f;
    }
  Scene scene;
  scene.class_names = classes;
  scene.map = map;
  scene.world_T_sensor = Eigen::Translation3d(0.0, 0.0, 0.5) * Eigen::Isometry3d::Identity();
  const cv::Mat raised = renderer_->render(scene, Viewpoint::sensor);
  // At the horizon row the flat map shows background; the raised block shows tiles-ish colour.
  const Rgb centre = pixel(raised, side / 2, side / 2 - 10);
  EXPECT_FALSE(near(centre, {26, 26, 31}, 10)) << "the raised block is missing";
  auto flat = std::make_shared<pcl_terrain::SceneMap>(*map);
  flat->elevation_m.setZero();
  scene.map = flat;
  const cv::Mat level = renderer_->render(scene, Viewpoint::sensor);
  EXPECT_TRUE(near(pixel(level, side / 2, side / 2 - 10), {26, 26, 31}));
}

TEST_F(SceneRendererTest, CloudPointsTruePoseAndCameraPanelAppearWhereExpected)
{
  Scene scene;
  scene.cloud.positions = {{3.0f, 1.0f, 0.0f}};
  scene.cloud.colours = {{{10, 200, 90}}};
  scene.localization.truth = Eigen::Vector3d(1.0, -1.0, 0.0);
  scene.camera_panel = cv::Mat(50, 100, CV_8UC3, cv::Scalar(255, 0, 0)); // blue in BGR
  SceneRendererParameters parameters = renderer_->parameters();
  parameters.point_size_px = 9.0f;
  SceneRenderer renderer(parameters);
  const cv::Mat image = renderer.render(scene, Viewpoint::top_down);
  ASSERT_EQ(image.cols, side + 8 + 100 + 8);
  ASSERT_EQ(image.rows, side);
  const cv::Point point = topDownPixel(3.0, 1.0);
  EXPECT_TRUE(near(pixel(image, point.x, point.y), {10, 200, 90}, 0));
  // The arrow of the true pose points along +x from (1, −1): its shaft at x = 1.4.
  const cv::Point shaft = topDownPixel(1.4, -1.0);
  EXPECT_TRUE(near(pixel(image, shaft.x, shaft.y), pcl_terrain::true_pose_colour, 0));
  EXPECT_TRUE(near(pixel(image, side + 8 + 50, 25), {0, 0, 255}, 0));
}

TEST_F(SceneRendererTest, RefusesScenesWhosePartsDisagree)
{
  Scene scene;
  scene.cloud.positions = {{0.0f, 0.0f, 0.0f}};
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer::render] 0 colours for 1 cloud points; expected one per point");

  scene = Scene();
  scene.class_names = classes;
  scene.grid = pcl_terrain::SceneGrid{grid({{0, 0.0f}}), Eigen::Isometry3f::Identity(), {1, 2}};
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer::render] 2 cell classes for a grid of 64 cells; expected one per cell or none");
  scene.grid->cell_classes.assign(64, 6);
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer::render] cell 0 has class 6; expected 0 … 5 or no_class");

  scene = Scene();
  scene.class_names = classes;
  auto map = std::make_shared<pcl_terrain::SceneMap>();
  map->classes.setZero(2, 3);
  map->elevation_m.setZero(3, 2);
  scene.map = map;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer::render] the elevation raster is 3 × 2, the class raster 2 × 3; "
            "expected the same size or no elevation");
  auto bad_resolution = std::make_shared<pcl_terrain::SceneMap>();
  bad_resolution->classes.setZero(2, 2);
  bad_resolution->resolution_m = 0.0;
  scene.map = bad_resolution;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer] map.resolution_m = 0; expected > 0");

  scene = Scene();
  scene.camera_panel = cv::Mat(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { renderer_->render(scene, Viewpoint::follow); }),
            "[pcl_terrain::SceneRenderer::render] the camera panel is not an 8-bit BGR image");
}

TEST(SceneRendererParameters, RefusesInvalidValues)
{
  SceneRendererParameters parameters;
  parameters.width = 10;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { parameters.validate(); }),
            "[pcl_terrain::SceneRenderer] width = 10; expected >= 64");
  parameters = SceneRendererParameters();
  parameters.sensor_view_angle_deg = 180.0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { SceneRenderer renderer(parameters); }),
            "[pcl_terrain::SceneRenderer] sensor_view_angle_deg = 180; expected in [1, 179]");
  parameters = SceneRendererParameters();
  parameters.top_down_half_height_m = -1.0;
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { parameters.validate("viewer."); }),
            "[pcl_terrain::SceneRenderer] viewer.top_down_half_height_m = -1; expected > 0");
}

TEST(Viewpoint, ParsesTheCommandLineNames)
{
  EXPECT_EQ(pcl_terrain::viewpointFromName("follow"), Viewpoint::follow);
  EXPECT_EQ(pcl_terrain::viewpointFromName("top"), Viewpoint::top_down);
  EXPECT_EQ(pcl_terrain::viewpointFromName("sensor"), Viewpoint::sensor);
  EXPECT_EQ(errorMessage<InvalidParameter>([] { pcl_terrain::viewpointFromName("side"); }),
            "[pcl_terrain::viewpointFromName] viewpoint = 'side'; expected follow, top or sensor");
}

TEST(SceneLayers, CloudByStatusColoursKeptOutliersAndInvalidReturns)
{
  pcl::PointCloud<pcl::PointXYZI> raw, valid;
  for (int i = 0; i < 4; ++i) {
    pcl::PointXYZI p;
    p.x = static_cast<float>(i);
    raw.push_back(p);
  }
  raw[3].x = std::numeric_limits<float>::quiet_NaN(); // no return at all: not drawn
  valid = raw;
  valid[1].x = std::numeric_limits<float>::quiet_NaN(); // an invalid return (e.g. intensity 0)
  const Eigen::Isometry3f world_T_sensor(Eigen::Translation3f(0.0f, 0.0f, 2.0f));
  const pcl_terrain::ScenePoints points = pcl_terrain::scene::cloudByStatus(raw, valid, {0}, world_T_sensor);
  ASSERT_EQ(points.positions.size(), 3u);
  EXPECT_TRUE(points.positions[1].isApprox(Eigen::Vector3f(1.0f, 0.0f, 2.0f)));
  EXPECT_EQ(points.colours[0], pcl_terrain::scene::kept_point_colour);
  EXPECT_EQ(points.colours[1], pcl_terrain::scene::invalid_point_colour);
  EXPECT_EQ(points.colours[2], pcl_terrain::scene::outlier_point_colour);

  EXPECT_EQ(errorMessage<InvalidParameter>([&] { pcl_terrain::scene::cloudByStatus(raw, valid, {4}, world_T_sensor); }),
            "[pcl_terrain::scene::cloudByStatus] kept index 4 outside the cloud of 4 points");
  EXPECT_EQ(errorMessage<InvalidParameter>(
                [&] { pcl_terrain::scene::cloudByClass(raw, world_T_sensor, {0, 1}, classes); }),
            "[pcl_terrain::scene::cloudByClass] 2 labels for a cloud of 4 points; expected one per point");
}

TEST(SceneLayers, CloudByClassAndHeightUseTheClassColoursAndTheGridImageRamp)
{
  pcl::PointCloud<pcl::PointXYZI> cloud;
  cloud.resize(2);
  cloud[1].z = 0.5f;
  const pcl_terrain::ScenePoints by_class =
      pcl_terrain::scene::cloudByClass(cloud, Eigen::Isometry3f::Identity(), {2, pcl_terrain::no_class}, classes);
  EXPECT_EQ(by_class.colours[0], pcl_terrain::classColour("grass", 2));
  EXPECT_EQ(by_class.colours[1], pcl_terrain::unclassified_colour);
  const pcl_terrain::ScenePoints by_height =
      pcl_terrain::scene::cloudByHeight(cloud, Eigen::Isometry3f::Identity(), 0.0f, 0.5f);
  // Jet: the low end is dark blue, the high end dark red.
  EXPECT_GT(by_height.colours[0][2], 100);
  EXPECT_LT(by_height.colours[0][0], 20);
  EXPECT_GT(by_height.colours[1][0], 100);
  EXPECT_LT(by_height.colours[1][2], 20);
}

} // namespace

namespace {

TEST(SceneLayers, BoxesFromObjectsTakeEachBoxIntoTheWorldWithItsClass)
{
  pcl_terrain::ClassifiedObjects objects;
  pcl_terrain::UprightBox box;
  box.centre = {1.0f, 0.0f};
  box.yaw_rad = 0.25f;
  box.length_m = 2.0f;
  box.width_m = 1.0f;
  box.height_m = 1.5f;
  objects.detected.features.boxes = {box};
  objects.classes = {1};
  // The ground frame 0.2 m up at (10, 5), turned a quarter left: its x axis is the world's y.
  Eigen::Isometry3d world_T_ground = Eigen::Isometry3d::Identity();
  world_T_ground.translation() = Eigen::Vector3d(10.0, 5.0, 0.2);
  world_T_ground.linear() = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<std::string> names{"boxwood", "car", "stone"};
  const auto boxes = pcl_terrain::scene::boxesFromObjects(objects, world_T_ground, names);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_NEAR(boxes[0].centre.x(), 10.0f, 1e-5f);
  EXPECT_NEAR(boxes[0].centre.y(), 6.0f, 1e-5f);
  EXPECT_NEAR(boxes[0].centre.z(), 0.2f + 0.75f, 1e-5f);
  EXPECT_NEAR(boxes[0].yaw_rad, static_cast<float>(M_PI / 2.0) + 0.25f, 1e-5f);
  EXPECT_EQ(boxes[0].size, Eigen::Vector3f(2.0f, 1.0f, 1.5f));
  EXPECT_EQ(boxes[0].label, "car");
  EXPECT_EQ(boxes[0].colour, pcl_terrain::classColour("car", 1));

  objects.classes = {3};
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { pcl_terrain::scene::boxesFromObjects(objects, world_T_ground, names); }),
            "[pcl_terrain::scene::boxesFromObjects] object 0: class 3; expected an index below 3 (the object model's classes)");
}

} // namespace
