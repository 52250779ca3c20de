// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Reading the YAML files of io (drives, maps) with errors that name FILE:LINE and the key.

#include <pcl_terrain/common/error.h>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace pcl_terrain::io {

inline std::string
where(const std::string& file, const YAML::Node& node)
{
  return file + ":" + std::to_string(node.Mark().line + 1);
}

/** \throws IoError for a missing file, InvalidInput for a syntax error */
inline YAML::Node
loadYaml(const std::string& path)
{
  if (!std::filesystem::is_regular_file(path))
    PCL_TERRAIN_THROW(IoError, path << ": no such file");
  try {
    return YAML::LoadFile(path);
  }
  catch (const YAML::ParserException& e) {
    PCL_TERRAIN_THROW(InvalidInput, path << ":" << e.mark.line + 1 << ": " << e.msg);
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
