// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <sample_worlds.h>
#include <scratch_directory.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/robot.h>
#include <pcl_terrain/simulation/world.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

using pcl_terrain_test::worlds_dir;

/** Writes `text` to the world file `name`.yaml in `scratch` and returns its path. */
std::string
writeWorld(const pcl_terrain_test::ScratchDirectory& scratch, const std::string& name, const std::string& text)
{
  const std::string path = scratch.file(name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

const char* const valid_world = R"(classes: [asphalt, grass]
default_class: asphalt
regions:
  - class: grass
    polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
obstacles:
  - {type: bench, centre: [2, 6]}
)";

TEST(WorldReader, ReadsTheCampusLoop)
{
  const World world = io::readWorld(worlds_dir + "campus_loop.yaml");
  EXPECT_EQ(world.classNames(),
            (std::vector<std::string>{"asphalt", "cobblestones", "grass", "gravel", "tiles", "obstacle"}));
  EXPECT_EQ(world.default_class, 2);
  EXPECT_TRUE(world.closed_loop);
  std::vector<Eigen::Vector2d> waypoints;
  for (const auto& w : world.waypoints)
    waypoints.push_back(w.cast<double>());
  EXPECT_NEAR(Trajectory(waypoints, true).length(), 120.0, 1e-9);
  // Every class occurs along the path.
  std::vector<bool> seen(5, false);
  for (double s = 0.0; s < 120.0; s += 0.25) {
    const Eigen::Vector2d p = Trajectory(waypoints, true).position(s);
    seen[static_cast<std::size_t>(world.classAt(static_cast<float>(p.x()), static_cast<float>(p.y())))] = true;
  }
  EXPECT_EQ(seen, std::vector<bool>(5, true));
  // The covered passage: a roof above the path.
  EXPECT_TRUE(world.occluded({30.0f, 20.0f, 0.5f}, Eigen::Vector3f::UnitZ(), 10.0f));
  EXPECT_FALSE(world.occluded({10.0f, 0.0f, 0.5f}, Eigen::Vector3f::UnitZ(), 10.0f));
}

TEST(WorldReader, ReadsEverySampleWorld)
{
  // The *_photos.yaml worlds draw on the shared data beside the repository, which a fresh clone
  // elsewhere lacks: then it must say where it looked and how to point it elsewhere.
  const bool photos_at_hand =
      std::filesystem::is_directory(std::string(PCL_TERRAIN_SHARED_DATA_DIR) + "/deep-pavements/images");
  for (const auto& entry : std::filesystem::directory_iterator(worlds_dir)) {
    if (entry.path().extension() != ".yaml")
      continue;
    if (entry.path().stem().string().find("_photos") != std::string::npos && !photos_at_hand) {
      const std::string message = errorMessage<InvalidInput>([&] { io::readWorld(entry.path().string()); });
      EXPECT_NE(message.find("ground_photos.root"), std::string::npos) << message;
      EXPECT_NE(message.find("--ground-photos DIR"), std::string::npos) << message;
      continue;
    }
    EXPECT_NO_THROW(io::readWorld(entry.path().string())) << entry.path();
  }
}

TEST(WorldReader, RegionsAndObstaclesAsWritten)
{
  const World world = io::parseWorld(valid_world, "valid");
  ASSERT_EQ(world.materials.size(), 2u);
  EXPECT_EQ(world.classAt(2.0f, 2.0f), 1);
  EXPECT_EQ(world.classAt(5.0f, 2.0f), 0);
  ASSERT_EQ(world.obstacles.size(), 1u);
  EXPECT_EQ(world.obstacles[0].object_class, "bench");
  EXPECT_FLOAT_EQ(world.obstacles[0].z_max_m, 0.45f);
  EXPECT_EQ(world.object_classes, std::vector<std::string>{"bench"});
}

struct BadWorld {
  const char* name;
  const char* text;
  int line;
  const char* expected;
};

class WorldReaderBadFile : public ::testing::TestWithParam<BadWorld> {};

TEST_P(WorldReaderBadFile, NamesFileAndLine)
{
  const BadWorld& bad = GetParam();
  const pcl_terrain_test::ScratchDirectory scratch;
  const std::string path = writeWorld(scratch, bad.name, bad.text);
  const std::string message = errorMessage<InvalidInput>([&] { io::readWorld(path); });
  EXPECT_NE(message.find(path + ":" + std::to_string(bad.line) + ":"), std::string::npos) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Kinds,
    WorldReaderBadFile,
    ::testing::Values(
        BadWorld{"unknown_class", "classes: [asphalt, grass]\ndefault_class: asphalt\nregions:\n  - class: lava\n    "
                                  "rectangle: [0, 0, 1, 1]\n",
                 4, "unknown class 'lava'; expected one of asphalt, grass"},
        BadWorld{"self_intersecting",
                 "default_class: asphalt\nregions:\n  - class: grass\n    polygon: [[0, 0], [2, 2], [2, 0], [0, 2]]\n", 4,
                 "self-intersecting"},
        BadWorld{"missing_field", "default_class: asphalt\nregions:\n  - rectangle: [0, 0, 1, 1]\n", 3,
                 "missing key 'class'"},
        BadWorld{"wrong_type", "default_class: asphalt\nregions: []\nobstacles:\n  - type: wall\n    centre: [1, 2]\n   "
                               " height: tall\n",
                 6, "height = 'tall' is not a number"},
        BadWorld{"unknown_key", "default_class: asphalt\nregions: []\nobstacle: []\n", 3, "unknown key 'obstacle'"},
        BadWorld{"unknown_obstacle", "default_class: asphalt\nregions: []\nobstacles:\n  - {type: dragon, centre: [0, 0]}\n",
                 4, "unknown obstacle type 'dragon'"},
        BadWorld{"bad_point", "default_class: asphalt\nregions:\n  - class: grass\n    polygon: [[0, 0], [1], [1, 1]]\n",
                 4, "is not a point; expected [x, y]"},
        BadWorld{"elevation_height", "default_class: asphalt\nregions: []\nelevations:\n  - rectangle: [0, 0, 1, 1]\n"
                                     "    height: high\n",
                 5, "elevations[0].height = 'high' is not a number"},
        BadWorld{"elevation_missing_height", "default_class: asphalt\nregions: []\nelevations:\n  - {rectangle: [0, 0, 1, 1]}\n",
                 4, "missing key 'height' in elevations[0]"},
        BadWorld{"elevation_steep", "default_class: asphalt\nregions: []\nelevations:\n  - rectangle: [0, 0, 1, 1]\n"
                                    "    height: 0\n    slope: [2, 0]\n",
                 6, "elevations[0].slope has a grade of 2"},
        BadWorld{"elevation_key", "default_class: asphalt\nregions: []\nelevations:\n  - {rectangle: [0, 0, 1, 1], height: 0, "
                                  "tilt: 3}\n",
                 4, "unknown key 'tilt' in elevations[0]"},
        // yaml-cpp's "bad conversion" escaped for a key that is a flow list (fuzz_world, corpus
        // world/key_that_is_a_list).
        BadWorld{"key_that_is_a_list", "default_class: asphalt\nregions:\n  - {class: grass, [3, -20]: 1}\n", 3,
                 "a key of regions[0] is a list or a mapping; expected a name"},
        BadWorld{"syntax", "default_class: asphalt\nregions: [\n", 3, ""},
        // Far-away items sized rasters of hundreds of GB (issue 15).
        BadWorld{"far_region", "default_class: asphalt\nregions:\n  - class: grass\n    rectangle: [0, 0, 1, 1]\n"
                               "  - class: grass\n    rectangle: [10000000, 10000000, 10000001, 10000001]\n",
                 5, "regions[1] makes the world's extent 1e+07 x 1e+07 m: a raster of 1e+07 x 1e+07 cells of 32 bytes "
                    "needs 3.2e+15 bytes"},
        BadWorld{"far_obstacle", "default_class: asphalt\nregions: []\nobstacles:\n  - {type: bench, centre: [0, 0]}\n"
                                 "  - {type: bench, centre: [10000000, 10000000]}\n",
                 5, "obstacles[1] makes the world's extent 1e+07 x 1e+07 m: a raster of"},
        BadWorld{"far_waypoint", "default_class: asphalt\nregions: []\ntrajectory:\n  waypoints: [[0, 0], "
                                 "[10000000, 10000000]]\n",
                 4, "trajectory.waypoints[1] makes the world's extent 1e+07 x 1e+07 m: a raster of 1e+07 x 1e+07 cells "
                    "of 32 bytes needs 3.2e+15 bytes; the budget is 2147483648 bytes"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(WorldReader, MissingFileIsAnIoError)
{
  EXPECT_NE(errorMessage<IoError>([] { io::readWorld("/nonexistent/world.yaml"); }).find("/nonexistent/world.yaml"),
            std::string::npos);
}

TEST(WorldCastRay, GroundAtTheAnalyticRange)
{
  const World world = World::flat(0);
  const float angle = 25.0f * 3.14159265f / 180.0f;
  const Eigen::Vector3f direction(std::cos(angle), 0.0f, -std::sin(angle));
  const WorldHit hit = world.castRay({0.0f, 0.0f, 0.5f}, direction);
  EXPECT_NEAR(hit.range, 0.5f / std::sin(angle), 1e-5f);
  EXPECT_NEAR(hit.point.x(), 0.5f / std::tan(angle), 1e-5f);
  EXPECT_EQ(hit.label, 0);
  EXPECT_EQ(hit.obstacle, -1);
}

/** A flat asphalt world with one elevation. */
World
elevated(const Elevation& elevation)
{
  World world = World::flat(0);
  world.elevations = {elevation};
  world.finalize();
  return world;
}

TEST(WorldCastRay, SlopeAtTheAnalyticRange)
{
  // z = 0.1 · x over x in [0, 20]: a 10 % grade rising east from the origin.
  Elevation ramp;
  ramp.polygon = {{0, -10}, {20, -10}, {20, 10}, {0, 10}};
  ramp.slope = {0.1f, 0.0f};
  const World world = elevated(ramp);
  EXPECT_FLOAT_EQ(world.groundHeight(5.0f, 3.0f), 0.5f);
  // Level at 1 m: meets the ramp where 0.1 x = 1.
  const WorldHit level = world.castRay({0.0f, 0.0f, 1.0f}, Eigen::Vector3f::UnitX());
  EXPECT_NEAR(level.range, 10.0f, 1e-4f);
  EXPECT_NEAR(level.point.z(), 1.0f, 1e-4f);
  const Eigen::Vector3f up = Eigen::Vector3f(-0.1f, 0.0f, 1.0f).normalized();
  EXPECT_NEAR(level.normal.dot(up), 1.0f, 1e-5f);
  // 25° down from 0.5 m at x = 1: 0.5 + 0.1 − t sin a = 0.1 (1 + t cos a)  ⇒  t = 0.5 / (sin a + 0.1 cos a).
  const float a = 25.0f * 3.14159265f / 180.0f;
  const WorldHit down = world.castRay({1.0f, 0.0f, 0.6f}, {std::cos(a), 0.0f, -std::sin(a)});
  EXPECT_NEAR(down.range, 0.5f / (std::sin(a) + 0.1f * std::cos(a)), 1e-4f);
  EXPECT_EQ(down.label, 0);
}

TEST(WorldCastRay, KerbTopHasItsHeightAndItsFaceStopsLowRays)
{
  // A sidewalk 12 cm above the road for x in [2, 10].
  Elevation sidewalk;
  sidewalk.polygon = {{2, -5}, {10, -5}, {10, 5}, {2, 5}};
  sidewalk.height_m = 0.12f;
  const World world = elevated(sidewalk);
  EXPECT_FLOAT_EQ(world.groundHeight(5.0f, 0.0f), 0.12f);
  EXPECT_FLOAT_EQ(world.groundHeight(1.0f, 0.0f), 0.0f);
  const WorldHit top = world.castRay({5.0f, 0.0f, 1.0f}, -Eigen::Vector3f::UnitZ());
  EXPECT_NEAR(top.range, 0.88f, 1e-5f);
  EXPECT_NEAR(top.point.z(), 0.12f, 1e-5f);
  // Level at 6 cm from the road: the kerb's face at x = 2, facing back along the ray.
  const WorldHit face = world.castRay({0.0f, 0.0f, 0.06f}, Eigen::Vector3f::UnitX());
  EXPECT_NEAR(face.range, 2.0f, 1e-5f);
  EXPECT_NEAR(face.normal.x(), -1.0f, 1e-6f);
  EXPECT_EQ(face.obstacle, -1);
  // Above the kerb it flies on; down onto the road before the kerb it meets z = 0.
  EXPECT_EQ(world.castRay({0.0f, 0.0f, 0.2f}, Eigen::Vector3f::UnitX()).label, no_class);
  const WorldHit road = world.castRay({0.0f, 0.0f, 0.5f}, Eigen::Vector3f(1.0f, 0.0f, -1.0f).normalized());
  EXPECT_NEAR(road.range, 0.5f * std::sqrt(2.0f), 1e-5f);
}

TEST(WorldReader, ElevationsAndObstaclesStandOnTheGround)
{
  const pcl_terrain_test::ScratchDirectory scratch;
  const std::string path = writeWorld(scratch, "elevations", R"(default_class: asphalt
regions: []
elevations:
  - {rectangle: [0, -5, 10, 5], height: 0, slope: [0.05, 0], origin: [0, 0]}
  - {rectangle: [10, -5, 20, 5], height: 0.5}
obstacles:
  - {type: bench, centre: [15, 0]}
)");
  const World world = io::readWorld(path);
  ASSERT_EQ(world.elevations.size(), 2u);
  EXPECT_FLOAT_EQ(world.groundHeight(4.0f, 0.0f), 0.2f);
  EXPECT_FLOAT_EQ(world.groundHeight(15.0f, 0.0f), 0.5f);
  EXPECT_FLOAT_EQ(world.obstacles[0].z_min_m, 0.5f);
  EXPECT_FLOAT_EQ(world.obstacles[0].z_max_m, 0.95f);
  // The ramp meets the plateau without a step: a level ray at 0.49 m grazes onto it, no face.
  const WorldHit hit = world.castRay({0.0f, 0.0f, 0.49f}, Eigen::Vector3f::UnitX());
  EXPECT_NEAR(hit.range, 9.8f, 1e-3f);
  EXPECT_GT(hit.normal.z(), 0.99f);
}

TEST(WorldCastRay, RotatedBoxAndCylinder)
{
  World world = World::flat(0);
  Obstacle box;
  box.centre = {5.0f, 0.0f};
  box.size = {2.0f, 2.0f};
  box.yaw_rad = 3.14159265f / 4.0f; // a corner points at the origin, √2 from the centre
  box.z_max_m = 2.0f;
  Obstacle cylinder;
  cylinder.shape = Shape::cylinder;
  cylinder.centre = {0.0f, 5.0f};
  cylinder.size = {0.5f, 0.0f};
  cylinder.z_max_m = 1.0f;
  world.obstacles = {box, cylinder};
  world.finalize();
  const WorldHit to_box = world.castRay({0.0f, 0.0f, 1.0f}, Eigen::Vector3f::UnitX());
  EXPECT_NEAR(to_box.range, 5.0f - std::sqrt(2.0f), 1e-4f);
  EXPECT_EQ(to_box.label, world.obstacleLabel());
  const WorldHit to_cylinder = world.castRay({0.0f, 0.0f, 0.5f}, Eigen::Vector3f::UnitY());
  EXPECT_NEAR(to_cylinder.range, 4.5f, 1e-4f);
  EXPECT_NEAR(to_cylinder.normal.y(), -1.0f, 1e-4f);
  // Over the cylinder's top: the ray passes and meets nothing.
  EXPECT_EQ(world.castRay({0.0f, 0.0f, 1.5f}, Eigen::Vector3f::UnitY()).label, no_class);
}

} // namespace
