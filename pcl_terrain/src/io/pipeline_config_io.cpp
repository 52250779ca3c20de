// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/pipeline_config_io.h>

#include "yaml_reading.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <variant>
#include <vector>

namespace pcl_terrain::io {

namespace {

constexpr float radians_per_degree = static_cast<float>(M_PI / 180.0);

/** One configurable value: its YAML key, a reference to it in a config, and what it means. */
struct Field {
  std::string key;
  std::variant<std::function<float&(PipelineConfig&)>,
               std::function<int&(PipelineConfig&)>,
               std::function<bool&(PipelineConfig&)>>
      access;
  std::string doc;
  float scale{1.0f}; ///< YAML value × scale = stored value (degrees → radians)
};

SensorMounting&
mounting(PipelineConfig& c)
{
  if (!c.ground.mounting)
    c.ground.mounting.emplace();
  return *c.ground.mounting;
}

const std::vector<Field>&
fields()
{
  using F = std::function<float&(PipelineConfig&)>;
  using I = std::function<int&(PipelineConfig&)>;
  using B = std::function<bool&(PipelineConfig&)>;
  static const std::vector<Field> table{
      {"filter.remove_zero_intensity", B([](PipelineConfig& c) -> bool& { return c.filter.remove_zero_intensity; }),
       "drop returns with intensity 0 (FX6: no measurement); false for KITTI"},
      {"filter.radius", F([](PipelineConfig& c) -> float& { return c.filter.radius; }),
       "radius outlier removal: neighbourhood radius r, m (§4.6: 0.15)"},
      {"filter.min_neighbours", I([](PipelineConfig& c) -> int& { return c.filter.min_neighbours; }),
       "radius outlier removal: neighbours m needed within r (§4.6: 3)"},
      {"ground.candidate_distance", F([](PipelineConfig& c) -> float& { return c.ground.candidate_distance; }),
       "d_min: fit only points this close to the reference plane, m (§4.6: 0.1)"},
      {"ground.msac_distance", F([](PipelineConfig& c) -> float& { return c.ground.msac_distance; }),
       "MSAC inlier threshold, m (§4.6: 0.1)"},
      {"ground.max_iterations", I([](PipelineConfig& c) -> int& { return c.ground.max_iterations; }),
       "MSAC iterations at most (§4.6: 100)"},
      {"ground.min_candidate_fraction", F([](PipelineConfig& c) -> float& { return c.ground.min_candidate_fraction; }),
       "m: update the reference only if this fraction of points is near it (not in the dissertation)"},
      {"ground.max_average_count", I([](PipelineConfig& c) -> int& { return c.ground.max_average_count; }),
       "running-average weight limit k; 0 = unlimited (the dissertation's average)"},
      {"ground.mounting.height", F([](PipelineConfig& c) -> float& { return mounting(c).height_m; }),
       "sensor height above ground, m (data set II, §5.4: about 0.5)"},
      {"ground.mounting.pitch_deg", F([](PipelineConfig& c) -> float& { return mounting(c).pitch_rad; }),
       "sensor pitch, degrees, nose down positive (data set II: about 25)", radians_per_degree},
      {"ground.mounting.roll_deg", F([](PipelineConfig& c) -> float& { return mounting(c).roll_rad; }),
       "sensor roll, degrees, left side up positive", radians_per_degree},
      {"grid.x_min", F([](PipelineConfig& c) -> float& { return c.grid.geometry.x_min; }),
       "near edge of the grid, m ahead of the sensor footprint"},
      {"grid.x_max", F([](PipelineConfig& c) -> float& { return c.grid.geometry.x_max; }), "far edge, m"},
      {"grid.y_min", F([](PipelineConfig& c) -> float& { return c.grid.geometry.y_min; }), "right edge, m"},
      {"grid.y_max", F([](PipelineConfig& c) -> float& { return c.grid.geometry.y_max; }), "left edge, m"},
      {"grid.cell_size", F([](PipelineConfig& c) -> float& { return c.grid.geometry.cell_size; }),
       "cell side, m (§4.6: 0.2)"},
      {"grid.obstacle_height", F([](PipelineConfig& c) -> float& { return c.grid.obstacle_height; }),
       "cells higher than this hold an obstacle, m (0.15)"},
      {"grid.min_points", I([](PipelineConfig& c) -> int& { return c.grid.min_points; }),
       "points a cell needs to be classified (§4.6: 10)"},
      {"map.resolution", F([](PipelineConfig& c) -> float& { return c.map.resolution; }),
       "side of a map cell, m (§4.6: 0.2, as the grid's cells)"},
      {"map.max_cells", I([](PipelineConfig& c) -> int& { return c.map.max_cells; }),
       "most cells the growing map may have (2^26: 2.7 km^2 at 0.2 m)"},
      {"map.min_probability", F([](PipelineConfig& c) -> float& { return c.map.min_probability; }),
       "clamping: no map probability below this; 0 = none (§6.3.2, Eq. 6.4-6.6)"},
      {"map.centre_point", B([](PipelineConfig& c) -> bool& { return c.map.centre_point; }),
       "enter a grid cell only into the map cell under its centre (false: clipped areas, Eq. 6.1-6.3)"},
      {"elevation.reset_height", F([](PipelineConfig& c) -> float& { return c.elevation.reset_height; }),
       "heights below this are 'almost zero': Kalman update despite |h - z| > sigma_h (§6.4), m (0.05)"},
      {"elevation.obstacle_height", F([](PipelineConfig& c) -> float& { return c.elevation.obstacle_height; }),
       "tau: a map cell with h > tau is an obstacle (Eq. 6.9), m (0.15)"},
      {"elevation.min_variance", F([](PipelineConfig& c) -> float& { return c.elevation.min_variance; }),
       "floor of the plane's height variance sigma_z^2, m^2 (1e-4)"},
  };
  return table;
}

/** Stores one scalar into its field, with a type error naming file, line and key. */
void
assign(const Field& field, const YAML::Node& node, PipelineConfig& config, const std::string& source)
{
  const auto fail = [&](const char* expected) {
    PCL_TERRAIN_THROW(InvalidParameter, where(source, node) << ": " << field.key << ": expected "
                                               << expected << ", got '" << node.Scalar() << "'");
  };
  if (!node.IsScalar())
    fail("a single value");
  std::visit(
      [&](const auto& access) {
        using T = std::decay_t<decltype(access(config))>;
        T value{};
        if (!YAML::convert<T>::decode(node, value)) {
          // A number that parses but does not fit says so, rather than "not a number".
          double wide = 0.0;
          const bool is_number = !std::is_same_v<T, bool> && YAML::convert<double>::decode(node, wide);
          if (is_number && std::is_same_v<T, float>)
            fail("a number within ±3.4e38 (32-bit float)");
          if (is_number && std::is_same_v<T, int> && wide == std::floor(wide))
            fail("an integer within ±2147483647");
          fail(std::is_same_v<T, bool> ? "true or false" : std::is_same_v<T, int> ? "an integer" : "a number");
        }
        if constexpr (std::is_same_v<T, float>)
          access(config) = value * field.scale;
        else
          access(config) = value;
      },
      field.access);
}

/** Walks the mapping, assigning every leaf; records the line of each key for later errors. */
void
walk(const YAML::Node& node,
     const std::string& prefix,
     PipelineConfig& config,
     const std::string& source,
     std::map<std::string, int>& lines)
{
  const std::string section = prefix.empty() ? "the config" : prefix.substr(0, prefix.size() - 1);
  if (!node.IsMap())
    PCL_TERRAIN_THROW(InvalidParameter, where(source, node) << ": " << section << ": expected a mapping of keys");
  for (const auto& entry : node) {
    // A YAML key can itself be a list or a mapping, which as<std::string>() refuses with yaml-cpp's
    // "bad conversion" (found by fuzz_pipeline_config, corpus pipeline_config/key_that_is_a_list).
    if (entry.first.IsSequence() || entry.first.IsMap())
      PCL_TERRAIN_THROW(InvalidParameter, where(source, entry.first) << ": a key of " << section
                                                 << " is a list or a mapping; expected a name");
    const std::string key = prefix + entry.first.as<std::string>();
    lines[key] = lineOf(entry.first);
    if (entry.second.IsMap()) {
      walk(entry.second, key + ".", config, source, lines);
      continue;
    }
    const auto& table = fields();
    const auto field = std::find_if(table.begin(), table.end(), [&](const Field& f) { return f.key == key; });
    if (field == table.end()) {
      const bool is_section = std::any_of(table.begin(), table.end(),
                                          [&](const Field& f) { return f.key.rfind(key + ".", 0) == 0; });
      if (is_section)
        PCL_TERRAIN_THROW(InvalidParameter, source << ":" << lines[key] << ": " << key << ": expected a mapping of keys");
      std::ostringstream known;
      for (const auto& f : table)
        if (f.key.compare(0, prefix.size(), prefix) == 0)
          known << " " << f.key;
      PCL_TERRAIN_THROW(InvalidParameter, source << ":" << lines[key] << ": unknown key '" << key << "'"
                                                 << (known.str().empty() ? std::string() : "; known keys here:" + known.str()));
    }
    assign(*field, entry.second, config, source);
  }
}

} // namespace

PipelineConfig
parsePipelineConfig(const std::string& yaml_text, const std::string& source_name)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::DeepRecursion& e) {
    PCL_TERRAIN_THROW(InvalidParameter, where(source_name, e.mark) << ": nested deeper than "
                                                    << e.depth() - 1 << " levels; expected a config of a few levels");
  }
  catch (const YAML::Exception& e) {
    PCL_TERRAIN_THROW(InvalidParameter, where(source_name, e.mark) << ": YAML syntax error: " << e.msg);
  }
  PipelineConfig config;
  if (root.IsNull())
    return config;
  std::map<std::string, int> lines;
  walk(root, "", config, source_name, lines);
  try {
    config.validate();
  }
  catch (const InvalidParameter& e) {
    const auto line = lines.find(e.parameter());
    PCL_TERRAIN_THROW(InvalidParameter, source_name << (line != lines.end() ? ":" + std::to_string(line->second) : std::string())
                                                    << ": " << e.message());
  }
  return config;
}

PipelineConfig
loadPipelineConfig(const std::string& path)
{
  return parsePipelineConfig(readTextFile(path, "the config file"), path);
}

std::vector<std::string>
splitKey(const std::string& key)
{
  std::vector<std::string> parts;
  std::istringstream in(key);
  for (std::string part; std::getline(in, part, '.');)
    parts.push_back(part);
  return parts;
}

std::string
pipelineConfigToYaml(const PipelineConfig& config)
{
  std::ostringstream out;
  PipelineConfig copy = config; // the accessors hand out references
  std::vector<std::string> previous;
  for (const auto& field : fields()) {
    if (field.key.rfind("ground.mounting.", 0) == 0 && !config.ground.mounting)
      continue;
    const std::vector<std::string> parts = splitKey(field.key);
    // Open every section level in which this key differs from the previous one.
    std::size_t same = 0;
    while (same + 1 < parts.size() && same + 1 < previous.size() && parts[same] == previous[same])
      ++same;
    for (std::size_t level = same; level + 1 < parts.size(); ++level)
      out << std::string(2 * level, ' ') << parts[level] << ":\n";
    previous = parts;

    out << std::string(2 * (parts.size() - 1), ' ') << parts.back() << ": ";
    std::visit(
        [&](const auto& access) {
          using T = std::decay_t<decltype(access(copy))>;
          if constexpr (std::is_same_v<T, bool>)
            out << (access(copy) ? "true" : "false");
          else if constexpr (std::is_same_v<T, float>)
            out << access(copy) / field.scale;
          else
            out << access(copy);
        },
        field.access);
    out << "  # " << field.doc << "\n";
  }
  return out.str();
}

} // namespace pcl_terrain::io
