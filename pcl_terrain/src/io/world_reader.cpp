// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/io/image_io.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/world_reader.h>
#include <pcl_terrain/simulation/random_objects.h>

#include "yaml_reading.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace pcl_terrain::io {

namespace {

using simulation::Material;
using simulation::Obstacle;
using simulation::Relief;
using simulation::Shape;
using simulation::World;

constexpr float deg = 3.14159265358979f / 180.0f;

/// Ground photos are kept decoded (linear float RGB, 12 bytes a pixel): at most 512 MiB of them.
constexpr std::uint64_t ground_photo_budget_bytes = std::uint64_t{512} << 20;
/// A crop of street cobblestones shows a stone of ~10 cm in ~25 px (deep-pavements: 200 px crops of 6–8 stones).
constexpr float default_metres_per_pixel = 0.004f;

struct ObstacleDefaults {
  Shape shape;
  Eigen::Vector2f size;
  float z_min, z_max, reflectance;
  Rgb colour;
};

const std::map<std::string, ObstacleDefaults>&
obstacleDefaults()
{
  static const std::map<std::string, ObstacleDefaults> defaults{
      {"wall", {Shape::box, {4.0f, 0.25f}, 0.0f, 2.0f, 0.30f, {{170, 160, 150}}}},
      {"bench", {Shape::box, {1.6f, 0.5f}, 0.0f, 0.45f, 0.25f, {{120, 80, 50}}}},
      {"tree", {Shape::cylinder, {0.15f, 0.0f}, 0.0f, 3.0f, 0.40f, {{90, 70, 50}}}},
      {"bush", {Shape::cylinder, {0.6f, 0.0f}, 0.0f, 0.9f, 0.55f, {{60, 110, 45}}}},
      {"car", {Shape::box, {4.2f, 1.8f}, 0.0f, 1.5f, 0.20f, {{40, 60, 140}}}},
      {"stone", {Shape::cylinder, {0.3f, 0.0f}, 0.0f, 0.4f, 0.28f, {{130, 130, 125}}}},
      {"roof", {Shape::box, {6.0f, 4.0f}, 2.4f, 2.6f, 0.25f, {{110, 100, 95}}}},
      {"pole", {Shape::cylinder, {0.1f, 0.0f}, 0.0f, 3.0f, 0.30f, {{80, 80, 80}}}},
      {"board", {Shape::box, {0.02f, 0.5f}, 0.05f, 0.55f, 0.50f, {{255, 255, 255}}}},
  };
  return defaults;
}

/** The strict reader of one document: every access names the file and line on failure. */
class WorldDocumentReader {
public:
  WorldDocumentReader(std::string source, WorldReadOptions options)
    : source_(std::move(source)), options_(std::move(options))
  {}

  [[noreturn]] void
  fail(const YAML::Node& node, const std::string& what) const
  {
    PCL_TERRAIN_THROW(InvalidInput, where(source_, node) << ": " << what);
  }

  void
  keys(const YAML::Node& map, const std::string& what, std::initializer_list<const char*> allowed) const
  {
    if (!map.IsMap())
      fail(map, what + " is not a mapping; expected key: value pairs");
    for (const auto& entry : map) {
      // A key can be a list or a mapping in YAML; as<std::string>() would throw yaml-cpp's
      // "bad conversion" (found by fuzz_world, corpus world/key_that_is_a_list).
      if (entry.first.IsSequence() || entry.first.IsMap())
        fail(entry.first, "a key of " + what + " is a list or a mapping; expected a name");
      const std::string key = entry.first.as<std::string>();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* k) { return key == k; })) {
        std::string list;
        for (const char* k : allowed)
          list += std::string(list.empty() ? "" : ", ") + k;
        fail(entry.first, "unknown key '" + key + "' in " + what + "; expected one of " + list);
      }
    }
  }

  YAML::Node
  required(const YAML::Node& map, const char* key, const std::string& what) const
  {
    const YAML::Node node = map[key];
    if (!node)
      fail(map, "missing key '" + std::string(key) + "' in " + what);
    return node;
  }

  float
  number(const YAML::Node& node, const std::string& name) const
  {
    if (!node.IsScalar())
      fail(node, name + " is not a number");
    try {
      const double value = node.as<double>();
      if (!std::isfinite(value))
        fail(node, name + " is not finite");
      return static_cast<float>(value);
    }
    catch (const YAML::Exception&) {
      fail(node, name + " = '" + node.Scalar() + "' is not a number");
    }
  }

  float
  number(const YAML::Node& map, const char* key, float fallback, const std::string& what) const
  {
    const YAML::Node node = map[key];
    return node ? number(node, what + "." + key) : fallback;
  }

  std::string
  text(const YAML::Node& node, const std::string& name) const
  {
    if (!node.IsScalar())
      fail(node, name + " is not a string");
    return node.Scalar();
  }

  bool
  flag(const YAML::Node& node, const std::string& name) const
  {
    try {
      return node.as<bool>();
    }
    catch (const YAML::Exception&) {
      fail(node, name + " = '" + (node.IsScalar() ? node.Scalar() : std::string("…")) + "' is not true or false");
    }
  }

  Eigen::Vector2f
  point(const YAML::Node& node, const std::string& name) const
  {
    if (!node.IsSequence() || node.size() != 2)
      fail(node, name + " is not a point; expected [x, y]");
    return {number(node[0], name + "[0]"), number(node[1], name + "[1]")};
  }

  std::vector<Eigen::Vector2f>
  points(const YAML::Node& node, const std::string& name) const
  {
    if (!node.IsSequence())
      fail(node, name + " is not a list of points; expected [[x, y], …]");
    std::vector<Eigen::Vector2f> result;
    for (std::size_t i = 0; i < node.size(); ++i)
      result.push_back(point(node[i], name + "[" + std::to_string(i) + "]"));
    return result;
  }

  Rgb
  colour(const YAML::Node& node, const std::string& name) const
  {
    if (!node.IsSequence() || node.size() != 3)
      fail(node, name + " is not a colour; expected [r, g, b] in 0…255");
    Rgb rgb{};
    for (std::size_t i = 0; i < 3; ++i) {
      const float v = number(node[i], name);
      if (v < 0.0f || v > 255.0f)
        fail(node[i], name + " component " + std::to_string(v) + " outside 0…255");
      rgb[i] = static_cast<std::uint8_t>(std::lround(v));
    }
    return rgb;
  }

  Material
  material(const YAML::Node& node, const std::vector<Material>& defaults) const
  {
    Material m;
    if (node.IsScalar()) {
      m.name = node.Scalar();
      for (const Material& d : defaults)
        if (d.name == m.name)
          return d;
      return m;
    }
    keys(node, "a class",
         {"name", "reflectance_mean", "reflectance_sigma", "patch_sigma", "incidence_exponent", "range_gain",
          "shiny_fraction", "relief", "amplitude_m", "scale_m", "density", "shake", "colour", "colour_variation"});
    m.name = text(required(node, "name", "a class"), "name");
    for (const Material& d : defaults)
      if (d.name == m.name)
        m = d;
    const std::string what = "class " + m.name;
    m.reflectance_mean = number(node, "reflectance_mean", m.reflectance_mean, what);
    m.reflectance_sigma = number(node, "reflectance_sigma", m.reflectance_sigma, what);
    m.patch_sigma = number(node, "patch_sigma", m.patch_sigma, what);
    m.incidence_exponent = number(node, "incidence_exponent", m.incidence_exponent, what);
    m.range_gain = number(node, "range_gain", m.range_gain, what);
    m.shiny_fraction = number(node, "shiny_fraction", m.shiny_fraction, what);
    m.amplitude_m = number(node, "amplitude_m", m.amplitude_m, what);
    m.scale_m = number(node, "scale_m", m.scale_m, what);
    m.density = number(node, "density", m.density, what);
    m.shake = number(node, "shake", m.shake, what);
    m.colour_variation = number(node, "colour_variation", m.colour_variation, what);
    if (node["colour"])
      m.colour = colour(node["colour"], what + ".colour");
    if (node["relief"]) {
      static const std::map<std::string, Relief> reliefs{{"smooth", Relief::smooth},
                                                         {"tiles", Relief::tiles},
                                                         {"cobblestones", Relief::cobblestones},
                                                         {"gravel", Relief::gravel},
                                                         {"grass", Relief::grass}};
      const std::string relief = text(node["relief"], what + ".relief");
      const auto it = reliefs.find(relief);
      if (it == reliefs.end())
        fail(node["relief"], "unknown relief '" + relief + "'; expected smooth, tiles, cobblestones, gravel or grass");
      m.relief = it->second;
    }
    auto positive = [&](const char* key, float value, float low, float high) {
      if (!(value >= low && value <= high))
        fail(node[key] ? node[key] : node, what + "." + key + " = " + std::to_string(value) + "; expected in [" +
                                               std::to_string(low) + ", " + std::to_string(high) + "]");
    };
    positive("reflectance_mean", m.reflectance_mean, 0.001f, 0.999f);
    positive("reflectance_sigma", m.reflectance_sigma, 0.0f, 1.0f);
    positive("patch_sigma", m.patch_sigma, 0.0f, 1.0f);
    positive("incidence_exponent", m.incidence_exponent, 0.0f, 10.0f);
    positive("shiny_fraction", m.shiny_fraction, 0.0f, 1.0f);
    positive("amplitude_m", m.amplitude_m, 0.0f, 1.0f);
    positive("scale_m", m.scale_m, 0.001f, 10.0f);
    positive("density", m.density, 0.0f, 1000.0f);
    positive("shake", m.shake, 0.0f, 20.0f);
    return m;
  }

  int
  classIndex(const YAML::Node& node, const World& world, const std::string& name) const
  {
    const std::string cls = text(node, name);
    for (std::size_t k = 0; k < world.materials.size(); ++k)
      if (world.materials[k].name == cls)
        return static_cast<int>(k);
    std::string list;
    for (const Material& m : world.materials)
      list += (list.empty() ? "" : ", ") + m.name;
    fail(node, "unknown class '" + cls + "'; expected one of " + list);
  }

  /** The area of a region or elevation: one polygon, or one rectangle per segment of a path. */
  std::vector<std::vector<Eigen::Vector2f>>
  area(const YAML::Node& node, const std::string& what) const
  {
    const int shapes = (node["polygon"] ? 1 : 0) + (node["rectangle"] ? 1 : 0) + (node["path"] ? 1 : 0);
    if (shapes != 1)
      fail(node, what + " needs exactly one of polygon, rectangle or path (with width)");
    if (node["polygon"]) {
      std::vector<Eigen::Vector2f> polygon = points(node["polygon"], what + ".polygon");
      if (polygon.size() < 3)
        fail(node["polygon"], what + ".polygon has " + std::to_string(polygon.size()) + " vertices; expected at least 3");
      if (!isSimplePolygon(polygon))
        fail(node["polygon"], what + ".polygon is self-intersecting or degenerate; expected a simple polygon");
      return {std::move(polygon)};
    }
    if (node["rectangle"]) {
      const YAML::Node r = node["rectangle"];
      if (!r.IsSequence() || r.size() != 4)
        fail(r, what + ".rectangle is not [x_min, y_min, x_max, y_max]");
      const float x0 = number(r[0], what + ".rectangle"), y0 = number(r[1], what + ".rectangle");
      const float x1 = number(r[2], what + ".rectangle"), y1 = number(r[3], what + ".rectangle");
      if (!(x1 > x0 && y1 > y0))
        fail(r, what + ".rectangle is empty; expected x_max > x_min and y_max > y_min");
      return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
    }
    const std::vector<Eigen::Vector2f> path = points(node["path"], what + ".path");
    if (path.size() < 2)
      fail(node["path"], what + ".path has " + std::to_string(path.size()) + " points; expected at least 2");
    const float width = number(required(node, "width", what), what + ".width");
    if (!(width > 0.0f))
      fail(node["width"], what + ".width = " + std::to_string(width) + "; expected > 0");
    // One rectangle per segment, lengthened by half the width at both ends so that corners are covered.
    std::vector<std::vector<Eigen::Vector2f>> rectangles;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      Eigen::Vector2f along = path[i + 1] - path[i];
      if (along.norm() < 1e-6f)
        fail(node["path"], what + ".path repeats a point");
      along.normalize();
      const Eigen::Vector2f half_along = 0.5f * width * along;
      const Eigen::Vector2f half_across(-half_along.y(), half_along.x());
      const Eigen::Vector2f a = path[i] - half_along, b = path[i + 1] + half_along;
      rectangles.push_back({a - half_across, b - half_across, b + half_across, a + half_across});
    }
    return rectangles;
  }

  void
  region(const YAML::Node& node, std::size_t index, World& world) const
  {
    const std::string what = "regions[" + std::to_string(index) + "]";
    keys(node, what, {"class", "polygon", "rectangle", "path", "width"});
    const int cls = classIndex(required(node, "class", what), world, what + ".class");
    for (std::vector<Eigen::Vector2f>& polygon : area(node, what))
      world.regions.push_back({cls, std::move(polygon)});
  }

  void
  elevation(const YAML::Node& node, std::size_t index, World& world) const
  {
    const std::string what = "elevations[" + std::to_string(index) + "]";
    keys(node, what, {"polygon", "rectangle", "path", "width", "height", "slope", "origin"});
    simulation::Elevation elevation;
    elevation.height_m = number(required(node, "height", what), what + ".height");
    if (node["slope"])
      elevation.slope = point(node["slope"], what + ".slope");
    if (node["origin"])
      elevation.origin = point(node["origin"], what + ".origin");
    if (!(std::abs(elevation.height_m) <= 10.0f))
      fail(node["height"], what + ".height = " + std::to_string(elevation.height_m) + "; expected within ±10 m");
    if (!(elevation.slope.norm() <= 1.0f))
      fail(node["slope"], what + ".slope has a grade of " + std::to_string(elevation.slope.norm()) +
                              "; expected at most 1 (45°)");
    for (std::vector<Eigen::Vector2f>& polygon : area(node, what)) {
      elevation.polygon = std::move(polygon);
      world.elevations.push_back(elevation);
    }
  }

  void
  obstacle(const YAML::Node& node, std::size_t index, World& world) const
  {
    const std::string what = "obstacles[" + std::to_string(index) + "]";
    keys(node, what,
         {"type", "shape", "centre", "size", "radius", "yaw_deg", "z_min", "height", "reflectance",
          "reflectance_sigma", "colour", "crown_radius", "crown_height", "squares"});
    const YAML::Node type_node = required(node, "type", what);
    const std::string type = text(type_node, what + ".type");
    const auto& defaults = obstacleDefaults();
    const auto it = defaults.find(type);
    if (it == defaults.end()) {
      std::string list;
      for (const auto& d : defaults)
        list += (list.empty() ? "" : ", ") + d.first;
      fail(type_node, "unknown obstacle type '" + type + "'; expected one of " + list);
    }
    const ObstacleDefaults& d = it->second;
    Obstacle ob;
    ob.object_class = type;
    ob.shape = d.shape;
    if (node["shape"]) {
      const std::string shape = text(node["shape"], what + ".shape");
      if (shape != "box" && shape != "cylinder")
        fail(node["shape"], what + ".shape = '" + shape + "'; expected box or cylinder");
      ob.shape = shape == "box" ? Shape::box : Shape::cylinder;
    }
    ob.centre = point(required(node, "centre", what), what + ".centre");
    ob.size = d.size;
    if (ob.shape == Shape::box && node["size"])
      ob.size = point(node["size"], what + ".size");
    if (ob.shape == Shape::cylinder)
      ob.size = Eigen::Vector2f(number(node, "radius", d.shape == Shape::cylinder ? d.size.x() : 0.5f, what), 0.0f);
    if (ob.shape == Shape::box && node["radius"])
      fail(node["radius"], what + ".radius is for cylinders; a box has size [length, width]");
    if (ob.shape == Shape::cylinder && node["size"])
      fail(node["size"], what + ".size is for boxes; a cylinder has radius");
    ob.yaw_rad = number(node, "yaw_deg", 0.0f, what) * deg;
    ob.z_min_m = number(node, "z_min", d.z_min, what);
    ob.z_max_m = ob.z_min_m + number(node, "height", d.z_max - d.z_min, what);
    ob.reflectance = number(node, "reflectance", d.reflectance, what);
    ob.reflectance_sigma = number(node, "reflectance_sigma", 0.04f, what);
    ob.colour = node["colour"] ? colour(node["colour"], what + ".colour") : d.colour;
    if (!(ob.size.x() > 0.0f) || (ob.shape == Shape::box && !(ob.size.y() > 0.0f)))
      fail(node, what + " has a size or radius <= 0; expected > 0");
    if (!(ob.z_max_m > ob.z_min_m) || ob.z_min_m < 0.0f)
      fail(node, what + " has height <= 0 or z_min < 0; expected height > 0, z_min >= 0");
    if (!(ob.reflectance > 0.0f && ob.reflectance < 1.0f))
      fail(node["reflectance"] ? node["reflectance"] : node,
           what + ".reflectance = " + std::to_string(ob.reflectance) + "; expected in (0, 1)");
    if (type == "board") {
      const float squares = number(node, "squares", 8.0f, what);
      if (!(squares >= 2.0f && squares <= 32.0f))
        fail(node["squares"], what + ".squares; expected 2…32");
      ob.checkerboard_squares = static_cast<int>(squares);
    }
    else if (node["squares"]) {
      fail(node["squares"], what + ".squares is only for type board");
    }
    world.obstacles.push_back(ob);
    if (type == "tree") {
      const float crown_radius = number(node, "crown_radius", 1.2f, what);
      const float crown_height = number(node, "crown_height", 2.5f, what);
      if (crown_radius > 0.0f && crown_height > 0.0f) {
        Obstacle crown = ob;
        crown.part_of = static_cast<int>(world.obstacles.size()) - 1;
        crown.shape = Shape::cylinder;
        crown.size = Eigen::Vector2f(crown_radius, 0.0f);
        crown.z_min_m = ob.z_max_m - 1.0f;
        crown.z_max_m = crown.z_min_m + crown_height;
        crown.reflectance = 0.6f;
        crown.colour = Rgb{{50, 100, 40}};
        world.obstacles.push_back(crown);
      }
    }
    else if (node["crown_radius"] || node["crown_height"]) {
      fail(node, what + ": crown_radius and crown_height are only for type tree");
    }
  }

  /** A `random_objects` entry: drawn later from the simulation seed (placeRandomObjects()). */
  void
  randomObjects(const YAML::Node& node, std::size_t index, World& world) const
  {
    const std::string what = "random_objects[" + std::to_string(index) + "]";
    keys(node, what, {"classes", "count_per_class", "area", "clearance", "route_clearance"});
    simulation::RandomObjects request;
    if (node["classes"]) {
      const YAML::Node classes = node["classes"];
      if (!classes.IsSequence())
        fail(classes, what + ".classes is not a list");
      const auto& known = simulation::randomObjectClasses();
      for (std::size_t k = 0; k < classes.size(); ++k) {
        request.classes.push_back(text(classes[k], what + ".classes"));
        if (std::find(known.begin(), known.end(), request.classes.back()) == known.end()) {
          std::string list;
          for (const auto& name : known)
            list += (list.empty() ? "" : ", ") + name;
          fail(classes[k], what + ".classes: unknown object class '" + request.classes.back() + "'; expected one of " +
                               list);
        }
      }
    }
    const float count = number(required(node, "count_per_class", what), what + ".count_per_class");
    if (!(count >= 0.0f) || count != std::floor(count))
      fail(node["count_per_class"], what + ".count_per_class; expected an integer >= 0");
    // A few bytes of YAML ask for count × classes objects: their obstacles (and their entries in
    // the world's candidate grid) count in the raster budget, before the float becomes an int.
    const std::size_t classes = request.classes.empty() ? simulation::randomObjectClasses().size() : request.classes.size();
    std::ostringstream objects;
    objects << where(source_, node["count_per_class"]) << ": " << what << ".count_per_class " << count
            << " asks for " << count << " x " << classes << " objects";
    requireRasterBudget(static_cast<double>(count) * static_cast<double>(classes), simulation::max_random_object_parts,
                        sizeof(simulation::Obstacle) + sizeof(int), default_raster_budget_bytes, objects.str());
    request.count_per_class = static_cast<int>(count);
    const std::vector<Eigen::Vector2f> area = points(required(node, "area", what), what + ".area");
    if (area.size() != 2 || !(area[1].x() > area[0].x() && area[1].y() > area[0].y()))
      fail(node["area"], what + ".area; expected [[x_min, y_min], [x_max, y_max]] with max > min");
    request.area_min = area[0];
    request.area_max = area[1];
    request.clearance_m = number(node, "clearance", request.clearance_m, what);
    request.route_clearance_m = number(node, "route_clearance", request.route_clearance_m, what);
    if (!(request.clearance_m >= 0.0f) || !(request.route_clearance_m >= 0.0f))
      fail(node, what + ": clearance and route_clearance must be >= 0");
    world.random_objects.push_back(request);
  }

  /** The image files of a class folder, sorted by name, the subset's share of them. */
  std::vector<std::string>
  photoFiles(const YAML::Node& node, const std::string& folder, const std::string& subset, const std::string& what) const
  {
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error))
      fail(node, what + ": folder '" + folder + "' does not exist; expected a folder of photographs");
    std::vector<std::string> all;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error))
      if (entry.is_regular_file(error))
        all.push_back(entry.path().string());
    std::sort(all.begin(), all.end());
    std::vector<std::string> chosen;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (subset == "all" || (subset == "even") == (k % 2 == 0))
        chosen.push_back(all[k]);
    if (chosen.empty())
      fail(node, what + ": folder '" + folder + "' has " + std::to_string(all.size()) + " files, none in subset '" +
                     subset + "'; expected at least one photograph");
    return chosen;
  }

  /** The number `key` of `map` (or `fallback`), refused outside [low, high]. */
  float
  bounded(const YAML::Node& map, const char* key, float fallback, float low, float high, const std::string& in) const
  {
    const float value = number(map, key, fallback, in);
    if (!(value >= low && value <= high))
      fail(map[key], in + "." + key + " = " + std::to_string(value) + "; expected in [" + std::to_string(low) + ", " +
                         std::to_string(high) + "]");
    return value;
  }

  /** `camera`: the simulated camera's exposure, sensor noise and encoding (simulation::CameraResponse). */
  void
  camera(const YAML::Node& node, World& w) const
  {
    const std::string what = "camera";
    keys(node, what,
         {"response", "auto_exposure", "target_mean", "exposure", "max_gain", "full_well", "read_noise", "white_balance",
          "max_white_balance_gain"});
    simulation::CameraResponse::Parameters p;
    if (node["response"]) {
      const std::string response = text(node["response"], what + ".response");
      if (response != "linear" && response != "srgb")
        fail(node["response"], what + ".response = '" + response + "'; expected linear or srgb");
      p.encoding = response == "linear" ? simulation::CameraResponse::Encoding::linear
                                        : simulation::CameraResponse::Encoding::srgb;
    }
    if (node["auto_exposure"])
      p.auto_exposure = flag(node["auto_exposure"], what + ".auto_exposure");
    p.target_mean = bounded(node, "target_mean", p.target_mean, 0.01f, 0.99f, what);
    p.exposure = bounded(node, "exposure", p.exposure, 1e-4f, 1e4f, what);
    p.max_gain = bounded(node, "max_gain", p.max_gain, 1.0f, 1000.0f, what);
    p.full_well_electrons = bounded(node, "full_well", p.full_well_electrons, 1.0f, 1e7f, what);
    p.read_noise_electrons = bounded(node, "read_noise", p.read_noise_electrons, 0.0f, 1e4f, what);
    if (node["white_balance"]) {
      using Balance = simulation::CameraResponse::WhiteBalance;
      const std::string balance = text(node["white_balance"], what + ".white_balance");
      if (balance != "none" && balance != "grey_world" && balance != "white_patch")
        fail(node["white_balance"], what + ".white_balance = '" + balance + "'; expected none, grey_world or white_patch");
      p.white_balance = balance == "grey_world"    ? Balance::grey_world
                        : balance == "white_patch" ? Balance::white_patch
                                                   : Balance::none;
    }
    p.max_white_balance_gain = bounded(node, "max_white_balance_gain", p.max_white_balance_gain, 1.0f, 100.0f, what);
    w.camera.emplace(p);
  }

  /** `ground_photos`: per class the folders of real photographs the camera shows on its ground. */
  void
  groundPhotos(const YAML::Node& node, World& w) const
  {
    const std::string what = "ground_photos";
    keys(node, what, {"root", "metres_per_pixel", "tile_m", "scale_jitter", "subset", "classes"});
    std::string root = options_.ground_photos_root;
    if (root.empty()) {
      root = text(required(node, "root", what), what + ".root");
      const std::filesystem::path relative(root);
      if (relative.is_relative())
        root = (std::filesystem::path(source_).parent_path() / relative).lexically_normal().string();
    }
    const YAML::Node root_node = node["root"] ? node["root"] : node;
    std::error_code error;
    if (!std::filesystem::is_directory(root, error))
      fail(root_node, what + ".root '" + root + "' is not a folder; expected a folder of class folders (e.g. "
                      "deep-pavements' images/), or give `simulate --ground-photos DIR`");
    std::string subset = options_.ground_photos_subset;
    if (subset.empty())
      subset = node["subset"] ? text(node["subset"], what + ".subset") : "all";
    if (subset != "all" && subset != "even" && subset != "odd")
      fail(node["subset"] ? node["subset"] : node, what + ".subset = '" + subset + "'; expected all, even or odd");
    const float metres_per_pixel = bounded(node, "metres_per_pixel", default_metres_per_pixel, 1e-4f, 0.1f, what);
    simulation::GroundPhotoLibrary::Parameters parameters;
    parameters.tile_m = bounded(node, "tile_m", parameters.tile_m, 0.1f, 100.0f, what);
    parameters.scale_jitter = bounded(node, "scale_jitter", parameters.scale_jitter, 0.0f, 0.5f, what);
    auto library = std::make_shared<simulation::GroundPhotoLibrary>(w.texture_seed, parameters);
    const YAML::Node classes = required(node, "classes", what);
    if (!classes.IsMap() || classes.size() == 0)
      fail(classes, what + ".classes is not a mapping of class: [folder, …]");
    std::uint64_t pixels = 0;
    for (const auto& entry : classes) {
      const int cls = classIndex(entry.first, w, what + ".classes");
      const std::string in = what + ".classes." + entry.first.Scalar();
      // Either the list of folders or {folders, metres_per_pixel}. (A YAML::Node is a reference:
      // assigning one to another would overwrite the document, so each is initialized once.)
      const bool with_scale = entry.second.IsMap();
      if (with_scale)
        keys(entry.second, in, {"folders", "metres_per_pixel"});
      const YAML::Node folders = with_scale ? required(entry.second, "folders", in) : entry.second;
      const float class_scale =
          with_scale ? bounded(entry.second, "metres_per_pixel", metres_per_pixel, 1e-4f, 0.1f, in) : metres_per_pixel;
      if (!folders.IsSequence() || folders.size() == 0)
        fail(folders, in + " is not a list of folders; expected [folder, …] or {folders: […], metres_per_pixel: m}");
      std::vector<simulation::GroundPhoto> photos;
      for (std::size_t f = 0; f < folders.size(); ++f) {
        const std::string folder = (std::filesystem::path(root) / text(folders[f], in)).string();
        for (const std::string& file : photoFiles(folders[f], folder, subset, in)) {
          try {
            const cv::Mat image = readImage(file);
            pixels += image.total();
            requireRasterBudget(static_cast<double>(pixels), 1.0, sizeof(float) * 3, ground_photo_budget_bytes,
                                "the photos up to " + file);
            photos.push_back(simulation::GroundPhoto::fromImage(image, file));
          }
          catch (const Error& e) {
            fail(folders[f], in + ": " + e.message());
          }
        }
      }
      library->addClass(cls, std::move(photos), class_scale);
    }
    w.ground_photos = std::move(library);
  }

  /** Grows the world's extent by `item` (read from `node` under `key`) and checks the budget of
   * the rasters sized from it, so that the error names the item that breaks it: the region grid
   * of World (1 m cells of a candidate list each), the larger of the world's rasters per square
   * metre. A region 1e7 m away would otherwise ask for hundreds of GB. */
  void
  grow(Eigen::AlignedBox2f& extent, const Eigen::AlignedBox2f& item, const YAML::Node& node, const std::string& key) const
  {
    extent.extend(item);
    constexpr double cell_m = 1.0;
    constexpr std::uint64_t cell_bytes = sizeof(std::vector<int>) + 8;
    const Eigen::Vector2d size = extent.sizes().cast<double>() / cell_m;
    std::ostringstream what;
    what << where(source_, node) << ": " << key << " makes the world's extent " << extent.sizes().x()
         << " x " << extent.sizes().y() << " m";
    requireRasterBudget(std::ceil(size.x()) + 1.0, std::ceil(size.y()) + 1.0, cell_bytes, default_raster_budget_bytes,
                        what.str());
  }

  /** Calls parse(entry, index) for each entry of the list `key` of `map`, if present. */
  template <typename Parse>
  void
  list(const YAML::Node& map, const char* key, Parse&& parse) const
  {
    const YAML::Node node = map[key];
    if (!node)
      return;
    if (!node.IsSequence())
      fail(node, std::string(key) + " is not a list");
    for (std::size_t i = 0; i < node.size(); ++i)
      parse(node[i], i);
  }

  World
  world(const YAML::Node& root) const
  {
    if (!root.IsMap())
      fail(root, "a world file is a mapping; expected keys classes, default_class, regions, obstacles, trajectory");
    keys(root, "the world", {"name", "classes", "default_class", "regions", "elevations", "obstacles", "trajectory",
                             "map", "texture_seed", "random_objects", "ground_photos", "camera"});
    World w;
    const std::vector<Material> defaults = World::defaultMaterials();
    if (root["classes"]) {
      const YAML::Node classes = root["classes"];
      if (!classes.IsSequence() || classes.size() == 0)
        fail(classes, "classes is not a non-empty list");
      std::set<std::string> seen;
      for (const auto& entry : classes) {
        w.materials.push_back(material(entry, defaults));
        if (!seen.insert(w.materials.back().name).second)
          fail(entry, "class '" + w.materials.back().name + "' is listed twice");
        if (w.materials.back().name == obstacle_class_name)
          fail(entry, "'obstacle' is reserved for the obstacles; expected a terrain class");
      }
    }
    else {
      w.materials = defaults;
    }
    w.default_class = classIndex(required(root, "default_class", "the world"), w, "default_class");
    required(root, "regions", "the world");
    Eigen::AlignedBox2f extent;
    list(root, "regions", [&](const YAML::Node& node, std::size_t i) {
      const std::size_t first = w.regions.size();
      region(node, i, w);
      for (std::size_t k = first; k < w.regions.size(); ++k)
        grow(extent, polygonBounds(w.regions[k].polygon), node, "regions[" + std::to_string(i) + "]");
    });
    list(root, "elevations", [&](const YAML::Node& node, std::size_t i) { elevation(node, i, w); });
    list(root, "obstacles", [&](const YAML::Node& node, std::size_t i) {
      const std::size_t first = w.obstacles.size();
      obstacle(node, i, w);
      for (std::size_t k = first; k < w.obstacles.size(); ++k) {
        const Obstacle& ob = w.obstacles[k];
        const Eigen::Vector2f reach = Eigen::Vector2f::Constant(ob.size.norm());
        grow(extent, Eigen::AlignedBox2f(ob.centre - reach, ob.centre + reach), node,
             "obstacles[" + std::to_string(i) + "]");
      }
    });
    list(root, "random_objects", [&](const YAML::Node& node, std::size_t i) {
      randomObjects(node, i, w);
      const simulation::RandomObjects& request = w.random_objects.back();
      const Eigen::Vector2f reach = Eigen::Vector2f::Constant(simulation::max_random_object_reach_m);
      grow(extent, Eigen::AlignedBox2f(request.area_min - reach, request.area_max + reach), node["area"],
           "random_objects[" + std::to_string(i) + "].area");
    });
    if (root["trajectory"]) {
      const YAML::Node t = root["trajectory"];
      keys(t, "trajectory", {"waypoints", "closed", "speed_mps"});
      w.waypoints = points(required(t, "waypoints", "trajectory"), "trajectory.waypoints");
      if (w.waypoints.size() < 2)
        fail(t["waypoints"], "trajectory.waypoints has fewer than 2 points");
      for (std::size_t k = 0; k < w.waypoints.size(); ++k)
        grow(extent, Eigen::AlignedBox2f(w.waypoints[k], w.waypoints[k]), t["waypoints"][k],
             "trajectory.waypoints[" + std::to_string(k) + "]");
      if (t["closed"])
        w.closed_loop = flag(t["closed"], "trajectory.closed");
      w.speed_mps = number(t, "speed_mps", w.speed_mps, "trajectory");
      if (!(w.speed_mps > 0.0f))
        fail(t["speed_mps"], "trajectory.speed_mps; expected > 0");
    }
    if (root["map"]) {
      const YAML::Node m = root["map"];
      keys(m, "map", {"min", "max"});
      w.map_min = point(required(m, "min", "map"), "map.min");
      w.map_max = point(required(m, "max", "map"), "map.max");
      if (!(w.map_max.x() > w.map_min.x() && w.map_max.y() > w.map_min.y()))
        fail(m, "map is empty; expected max > min");
      grow(extent, Eigen::AlignedBox2f(w.map_min, w.map_max), m, "map");
    }
    if (root["texture_seed"]) {
      const float seed = number(root["texture_seed"], "texture_seed");
      if (seed < 0.0f || seed != std::floor(seed))
        fail(root["texture_seed"], "texture_seed; expected an unsigned integer");
      w.texture_seed = static_cast<std::uint32_t>(seed);
    }
    if (root["ground_photos"])
      groundPhotos(root["ground_photos"], w);
    else if (!options_.ground_photos_root.empty())
      fail(root, "--ground-photos " + options_.ground_photos_root +
                     " given, but the world has no ground_photos block; expected one naming the class folders per class");
    if (root["camera"])
      camera(root["camera"], w);
    try {
      w.finalize();
      // Obstacle heights in the file are above the ground under the obstacle's centre.
      if (!w.elevations.empty()) {
        for (Obstacle& ob : w.obstacles) {
          const float ground = w.groundHeight(ob.centre.x(), ob.centre.y());
          ob.z_min_m += ground;
          ob.z_max_m += ground;
        }
        w.finalize();
      }
    }
    catch (const InvalidParameter& e) {
      fail(root, e.message());
    }
    return w;
  }

private:
  std::string source_;
  WorldReadOptions options_;
};

} // namespace

std::vector<std::string>
worldObstacleTypes()
{
  std::vector<std::string> types;
  for (const auto& d : obstacleDefaults())
    types.push_back(d.first);
  return types;
}

simulation::World
parseWorld(const std::string& yaml_text, const std::string& source_name, const WorldReadOptions& options)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::ParserException& e) {
    PCL_TERRAIN_THROW(InvalidInput, where(source_name, e.mark) << ": " << e.msg);
  }
  return WorldDocumentReader(source_name, options).world(root);
}

simulation::World
readWorld(const std::string& path, const WorldReadOptions& options)
{
  return parseWorld(readTextFile(path, "the world file"), path, options);
}

simulation::Trajectory
readTrajectory(const std::string& path, bool closed)
{
  requireRegularFile(path, "trajectory file");
  std::ifstream in(path);
  if (!in)
    PCL_TERRAIN_THROW(IoError, path << ": cannot open the trajectory file");
  std::vector<Eigen::Vector2d> points;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double x = 0.0, y = 0.0;
    std::string rest;
    if (!(fields >> x)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << number << ": '" << line << "' is not 'x,y'");
    }
    if (!(fields >> y) || (fields >> rest) || !std::isfinite(x) || !std::isfinite(y))
      PCL_TERRAIN_THROW(InvalidInput, path << ":" << number << ": '" << line << "' is not 'x,y'");
    points.emplace_back(x, y);
  }
  if (points.size() < 2)
    PCL_TERRAIN_THROW(InvalidInput, path << ": " << points.size() << " waypoints; expected at least 2");
  try {
    return simulation::Trajectory(std::move(points), closed);
  }
  catch (const InvalidParameter& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ": " << e.message());
  }
}


} // namespace pcl_terrain::io
