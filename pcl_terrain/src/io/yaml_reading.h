// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Reading the YAML files of io (drives, maps, configs, worlds, label maps) with errors that name
// FILE:LINE and the key.

#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/input_limits.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <initializer_list>
#include <string>

namespace pcl_terrain::io {

/** `FILE:LINE` (1-based) of a position in a YAML text, or just `FILE` when yaml-cpp has none. */
inline std::string
where(const std::string& file, const YAML::Mark& mark)
{
  return mark.is_null() || mark.line < 0 ? file : file + ":" + std::to_string(mark.line + 1);
}

/** `FILE:LINE` of a node (where(file, node.Mark())). */
inline std::string
where(const std::string& file, const YAML::Node& node)
{
  return where(file, node.Mark());
}

/** The 1-based line of a node, 0 when yaml-cpp has no position for it. */
inline int
lineOf(const YAML::Node& node)
{
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? 0 : mark.line + 1;
}

/** \throws IoError for a missing or irregular file, InvalidInput for a syntax error */
inline YAML::Node
loadYaml(const std::string& path)
{
  requireRegularFile(path, "YAML file");
  try {
    return YAML::LoadFile(path);
  }
  catch (const YAML::ParserException& e) {
    PCL_TERRAIN_THROW(InvalidInput, where(path, e.mark) << ": " << e.msg);
  }
  catch (const YAML::Exception& e) {
    PCL_TERRAIN_THROW(IoError, path << ": " << e.what());
  }
}

inline YAML::Node
required(const YAML::Node& map, const char* key, const std::string& file)
{
  if (!map.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, where(file, map) << ": expected a mapping with key '" << key << "'");
  const YAML::Node node = map[key];
  if (!node)
    PCL_TERRAIN_THROW(InvalidInput, where(file, map) << ": missing key '" << key << "'");
  return node;
}

/** Rejects keys of `map` not in `known` (a misspelt key would otherwise be silently ignored), and
 * a `map` that is not a mapping or has a key that is a list or a mapping, whose Scalar() let
 * yaml-cpp's InvalidNode escape (found by fuzz_drive, corpus drive/lidar_block_that_is_a_list). */
inline void
requireKnownKeys(const YAML::Node& map, std::initializer_list<const char*> known, const std::string& file)
{
  std::string list;
  for (const char* k : known)
    list += (list.empty() ? "" : ", ") + std::string(k);
  if (!map.IsMap())
    PCL_TERRAIN_THROW(InvalidInput, where(file, map) << ": expected a mapping of " << list);
  for (const auto& entry : map) {
    if (entry.first.IsSequence() || entry.first.IsMap())
      PCL_TERRAIN_THROW(InvalidInput, where(file, entry.first) << ": a key that is a list or a mapping; expected one of " << list);
    const std::string key = entry.first.Scalar();
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      PCL_TERRAIN_THROW(InvalidInput, where(file, entry.first) << ": unknown key '" << key << "'; expected one of " << list);
    }
  }
}

template <typename T>
T
as(const YAML::Node& node, const char* key, const std::string& file, const char* expected)
{
  try {
    return node.as<T>();
  }
  catch (const YAML::Exception&) {
    PCL_TERRAIN_THROW(InvalidInput, where(file, node) << ": '" << key << "' is not " << expected);
  }
}

template <typename T>
T
get(const YAML::Node& map, const char* key, const std::string& file, const char* expected)
{
  return as<T>(required(map, key, file), key, file, expected);
}

} // namespace pcl_terrain::io
