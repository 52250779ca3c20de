// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <error_message.h>
#include <sample_worlds.h>

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/lidar_simulator.h>
#include <pcl_terrain/simulation/random_objects.h>

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::simulation;
using pcl_terrain_test::errorMessage;

using pcl_terrain_test::worlds_dir;

World
park(std::uint32_t seed)
{
  World world = io::readWorld(worlds_dir + "object_park.yaml");
  placeRandomObjects(world, seed);
  return world;
}

// The whole objects (first parts) per class.
std::map<std::string, std::vector<int>>
objectsByClass(const World& world)
{
  std::map<std::string, std::vector<int>> objects;
  for (int o = 0; o < static_cast<int>(world.obstacles.size()); ++o)
    if (world.obstacles[static_cast<std::size_t>(o)].part_of < 0)
      objects[world.obstacles[static_cast<std::size_t>(o)].object_class].push_back(o);
  return objects;
}

TEST(RandomObjects, TheParkHasItsCountsPerClassDrawnFromTheSeed)
{
  const World a = park(1);
  const auto objects = objectsByClass(a);
  ASSERT_EQ(objects.size(), 6u);
  // Two sides of the path: 3 cars, 5 birches, boxwoods and roses, 8 benches, 10 stones each.
  const std::map<std::string, std::size_t> expected{{"bench", 16}, {"birch", 10}, {"boxwood", 10},
                                                    {"car", 6},    {"roses", 10}, {"stone", 20}};
  for (const auto& name : randomObjectClasses())
    EXPECT_EQ(objects.at(name).size(), expected.at(name)) << name;
  EXPECT_TRUE(a.random_objects.empty());
  // In the order the requests draw them.
  EXPECT_EQ(a.object_classes, (std::vector<std::string>{"car", "birch", "boxwood", "roses", "bench", "stone"}));

  // The same seed, the same park; another seed, other places.
  const World again = park(1);
  const World other = park(2);
  ASSERT_EQ(again.obstacles.size(), a.obstacles.size());
  int moved = 0;
  for (std::size_t o = 0; o < a.obstacles.size(); ++o) {
    EXPECT_EQ(again.obstacles[o].centre, a.obstacles[o].centre);
    EXPECT_EQ(again.obstacles[o].size, a.obstacles[o].size);
    if (o < other.obstacles.size() && (other.obstacles[o].centre - a.obstacles[o].centre).norm() > 0.5f)
      ++moved;
  }
  EXPECT_GT(moved, static_cast<int>(a.obstacles.size()) * 9 / 10);
}

TEST(RandomObjects, ObjectsKeepTheirClearancesAndStayInTheirArea)
{
  const World world = park(5);
  for (std::size_t o = 0; o < world.obstacles.size(); ++o) {
    const Obstacle& ob = world.obstacles[o];
    if (ob.part_of >= 0)
      continue;
    // Every strip keeps 0.8 m from the path along y = 0, plus the object's own extent; cars stand
    // in the outer strips (3–5 m), the others in the inner ones (1.2–3.5 m).
    const float half_width = ob.shape == Shape::cylinder ? ob.size.x() : 0.0f;
    EXPECT_GE(std::abs(ob.centre.y()) - half_width, 0.8f) << ob.object_class << " " << o;
    EXPECT_GE(std::abs(ob.centre.y()), ob.object_class == "car" ? 3.0f : 1.2f);
    EXPECT_LE(std::abs(ob.centre.y()), ob.object_class == "car" ? 5.0f : 3.5f);
    EXPECT_GE(ob.centre.x(), 3.0f);
    EXPECT_LE(ob.centre.x(), 238.0f);
  }
}

TEST(RandomObjects, ShapesSizesAndReflectanceAreClassTypical)
{
  const World world = park(3);
  for (std::size_t o = 0; o < world.obstacles.size(); ++o) {
    const Obstacle& ob = world.obstacles[o];
    if (ob.part_of >= 0)
      continue;
    const float height = ob.z_max_m - ob.z_min_m;
    if (ob.object_class == "birch") {
      EXPECT_EQ(ob.shape, Shape::cylinder);
      EXPECT_GE(ob.size.x(), 0.08f);
      EXPECT_LE(ob.size.x(), 0.2f);
      EXPECT_GE(height, 6.0f);
      EXPECT_GE(ob.reflectance, 0.55f); // white bark: brighter than any car
      ASSERT_LT(o + 1, world.obstacles.size());
      EXPECT_EQ(world.obstacles[o + 1].part_of, static_cast<int>(o)); // its crown
      EXPECT_EQ(world.instanceOf(static_cast<int>(o) + 1), static_cast<int>(o));
    }
    else if (ob.object_class == "car") {
      EXPECT_EQ(ob.shape, Shape::box);
      EXPECT_GE(ob.size.x(), 3.8f);
      EXPECT_LE(ob.size.x(), 4.8f);
      EXPECT_GE(ob.z_min_m, 0.15f); // ground clearance
      EXPECT_LE(ob.reflectance, 0.45f);
    }
    else if (ob.object_class == "bench") {
      EXPECT_GE(ob.z_min_m, 0.33f); // the seat board, legs under it
      EXPECT_LE(ob.z_max_m, 0.48f);
    }
    else if (ob.object_class == "stone") {
      EXPECT_LE(height, 0.7f);
      EXPECT_LE(ob.reflectance, 0.35f);
    }
    else if (ob.object_class == "roses") {
      EXPECT_GE(ob.reflectance_sigma, 0.1f);
    }
  }
}

TEST(RandomObjects, PointsOfOnePartOrAnotherCarryTheirObjectsInstance)
{
  World world = World::flat();
  world.waypoints = {{0.0f, 0.0f}, {1.0f, 0.0f}};
  std::mt19937 rng{4};
  for (const Obstacle& part : drawObject("bench", {3.0f, 0.0f}, 1.5707963f, rng))
    world.obstacles.push_back(part); // parts refer to the first, index 0 here
  world.finalize();
  const LidarSimulator lidar(world, LidarModel::angularGrid());
  Eigen::Isometry3f world_T_lidar = Eigen::Isometry3f::Identity();
  world_T_lidar.translation() = Eigen::Vector3f(0.0f, 0.0f, 0.8f);
  const LidarScan scan = lidar.scan(world_T_lidar, 1);
  std::set<int> instances;
  int bench_points = 0;
  for (std::size_t i = 0; i < scan.instances.size(); ++i) {
    if (scan.instances[i] >= 0)
      instances.insert(scan.instances[i]);
    bench_points += scan.instances[i] >= 0 ? 1 : 0;
    EXPECT_EQ(scan.instances[i] >= 0, scan.objects[i] >= 0) << i;
  }
  EXPECT_GT(bench_points, 20);
  EXPECT_EQ(instances, std::set<int>{0});
}

// One seed places the same objects whatever the compiler: each draw comes from the stream at its
// documented place (random_objects.cpp), not in the unspecified order of a call's arguments. The
// oracle replays the stream by hand.
TEST(RandomObjects, EachDrawTakesItsPlaceInTheSeedsStreamWhateverTheCompiler)
{
  std::mt19937 oracle{11};
  const auto next = [&](float low, float high) { return std::uniform_real_distribution<float>(low, high)(oracle); };

  std::mt19937 rng{11};
  const std::vector<Obstacle> birch = drawObject("birch", {0.0f, 0.0f}, 0.0f, rng);
  ASSERT_EQ(birch.size(), 2u);
  const float height = next(6.0f, 12.0f), trunk_rho = next(0.55f, 0.70f), trunk_radius = next(0.08f, 0.20f);
  const float crown_rho = next(0.45f, 0.55f), crown_base = next(2.5f, 4.0f), crown_radius = next(1.5f, 2.5f);
  EXPECT_EQ(birch[0].z_max_m, height);
  EXPECT_EQ(birch[0].reflectance, trunk_rho);
  EXPECT_EQ(birch[0].size.x(), trunk_radius);
  EXPECT_EQ(birch[1].reflectance, crown_rho);
  EXPECT_EQ(birch[1].z_min_m, crown_base);
  EXPECT_EQ(birch[1].size.x(), crown_radius);

  const std::vector<Obstacle> roses = drawObject("roses", {0.0f, 0.0f}, 0.0f, rng);
  ASSERT_EQ(roses.size(), 1u);
  const float rho = next(0.30f, 0.42f), roses_height = next(0.5f, 1.3f), radius = next(0.25f, 0.7f);
  EXPECT_EQ(roses[0].reflectance, rho);
  EXPECT_EQ(roses[0].z_max_m, roses_height);
  EXPECT_EQ(roses[0].size.x(), radius);

  // A centre draws y before x, then the yaw.
  World world = World::flat();
  world.waypoints = {{0.0f, 0.0f}, {1.0f, 0.0f}};
  RandomObjects request;
  request.classes = {"roses"};
  request.count_per_class = 1;
  request.area_min = {10.0f, 10.0f};
  request.area_max = {20.0f, 30.0f};
  world.random_objects = {request};
  placeRandomObjects(world, 3);
  std::seed_seq sequence{3u, 0x0B7EC75u};
  oracle.seed(sequence);
  const float y = next(10.0f, 30.0f), x = next(10.0f, 20.0f);
  ASSERT_EQ(world.obstacles.size(), 1u);
  EXPECT_EQ(world.obstacles[0].centre, Eigen::Vector2f(x, y));
  EXPECT_EQ(world.obstacles[0].yaw_rad, next(0.0f, static_cast<float>(EIGEN_PI)));
}

TEST(RandomObjects, BadRequestsAreNamed)
{
  const std::string head = "default_class: grass\nregions: []\ntrajectory: {waypoints: [[0, 0], [10, 0]]}\n";
  EXPECT_EQ(errorMessage<InvalidInput>([&] {
              io::parseWorld(head + "random_objects:\n  - {count_per_class: 2, area: [[0, 2], [5, 4]], classes: [tulip]}\n",
                             "w.yaml");
            }),
            "w.yaml:5: random_objects[0].classes: unknown object class 'tulip'; expected one of bench, birch, boxwood, "
            "car, roses, stone");
  EXPECT_EQ(errorMessage<InvalidInput>([&] {
              io::parseWorld(head + "random_objects:\n  - {count_per_class: 2, area: [[0, 2], [0, 4]]}\n", "w.yaml");
            }),
            "w.yaml:5: random_objects[0].area; expected [[x_min, y_min], [x_max, y_max]] with max > min");
  EXPECT_EQ(errorMessage<InvalidInput>([&] {
              io::parseWorld(head + "random_objects:\n  - {count_per_class: 1.5, area: [[0, 2], [5, 4]]}\n", "w.yaml");
            }),
            "w.yaml:5: random_objects[0].count_per_class; expected an integer >= 0");
  // A count or an area the world's raster budget cannot hold fails at its line, before anything is drawn.
  EXPECT_NE(errorMessage<InvalidInput>([&] {
              io::parseWorld(head + "random_objects:\n  - {count_per_class: 1e12, area: [[0, 2], [5, 4]]}\n", "w.yaml");
            }).find("w.yaml:5: random_objects[0].count_per_class 1e+12 asks for 1e+12 x 6 objects: a raster of 6e+12 x 4 cells of "),
            std::string::npos);
  EXPECT_NE(errorMessage<InvalidInput>([&] {
              io::parseWorld(head + "random_objects:\n  - {count_per_class: 1, area: [[0, 2], [1e7, 4]]}\n", "w.yaml");
            }).find("w.yaml:5: random_objects[0].area makes the world's extent 1e+07 x "),
            std::string::npos);
  // Forty cars do not fit into 5 m × 2 m.
  World crowded = io::parseWorld(
      head + "random_objects:\n  - {count_per_class: 40, area: [[0, 3], [5, 5]], classes: [car]}\n", "w.yaml");
  EXPECT_NE(errorMessage<InvalidParameter>([&] { placeRandomObjects(crowded, 1); })
                .find(" of class car in the area [0 3] – [5 5] after 2000 draws; expected a larger area or fewer objects"),
            std::string::npos);
  std::mt19937 rng{1};
  EXPECT_EQ(errorMessage<InvalidParameter>([&] { drawObject("tulip", {0.0f, 0.0f}, 0.0f, rng); }),
            "[pcl_terrain::simulation::drawObject] object class 'tulip'; expected one of bench, birch, boxwood, car, "
            "roses, stone");
}

} // namespace
