// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/io/input_limits.h>
#include <pcl_terrain/io/label_map.h>

#include "yaml_reading.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace pcl_terrain::detail {
// Defined in the embedded_label_maps.cpp that CMake generates from samples/config/labels/*.yaml.
const std::vector<std::pair<const char*, const char*>>&
embeddedLabelMaps();
} // namespace pcl_terrain::detail

namespace pcl_terrain::io {

namespace {

constexpr const char* builtin_suffix = " (built-in)";

const char*
typeName(const YAML::Node& node)
{
  switch (node.Type()) {
  case YAML::NodeType::Null:
    return "null";
  case YAML::NodeType::Scalar:
    return "a scalar";
  case YAML::NodeType::Sequence:
    return "a sequence";
  case YAML::NodeType::Map:
    return "a map";
  default:
    return "undefined";
  }
}

[[noreturn]] void
fail(const std::string& source, const YAML::Node& node, const std::string& what)
{
  PCL_TERRAIN_THROW(InvalidParameter, where(source, node) << ": " << what);
}

std::string
joined(const std::vector<std::string>& names)
{
  std::string text;
  for (const auto& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text;
}

/** Strict decimal id: digits only, no sign, no leading zero (YAML 1.1 reads 040 as octal). */
bool
parseId(const std::string& text, std::uint32_t& id)
{
  if (text.empty() || text.size() > 10 || (text.size() > 1 && text.front() == '0'))
    return false;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9')
      return false;
    value = value * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (value > std::numeric_limits<std::uint32_t>::max())
    return false;
  id = static_cast<std::uint32_t>(value);
  return true;
}

// yaml-cpp marks an empty (null) node with the position of the token after it, often the next
// line, so errors about whole values and null entries point at the key that holds them.

std::vector<std::string>
parseClasses(const std::string& source, const YAML::Node& key, const YAML::Node& classes)
{
  if (!classes.IsSequence())
    fail(source, key, std::string("'classes' is ") + typeName(classes) +
                          "; expected a sequence of class names, e.g. [road, grass]");
  if (classes.size() == 0)
    fail(source, key, "'classes' is empty; expected at least one class name");
  std::vector<std::string> names;
  std::unordered_map<std::string, int> line_of_name; // not a search per name: maps may be large
  std::size_t i = 0;
  for (const YAML::Node& entry : classes) {
    if (!entry.IsScalar() || entry.Scalar().empty())
      fail(source, entry.IsNull() ? key : entry, "classes[" + std::to_string(i) + "] is " + typeName(entry) +
                              "; expected a class name");
    const std::string& name = entry.Scalar();
    const auto [previous, inserted] = line_of_name.emplace(name, lineOf(entry));
    if (!inserted)
      fail(source, entry, "classes: '" + name + "' is listed twice (first at line " +
                              std::to_string(previous->second) + "); expected distinct class names");
    names.push_back(name);
    ++i;
  }
  return names;
}

std::unordered_map<std::uint32_t, int>
parseLabels(const std::string& source,
            const YAML::Node& labels_key,
            const YAML::Node& labels,
            const std::vector<std::string>& names)
{
  if (!labels.IsMap())
    fail(source, labels_key, std::string("'labels' is ") + typeName(labels) +
                                 "; expected a map of raw id: class name, e.g. {40: road}");
  std::unordered_map<std::string, int> index_of_name;
  for (std::size_t k = 0; k < names.size(); ++k)
    index_of_name.emplace(names[k], static_cast<int>(k));
  std::unordered_map<std::uint32_t, int> class_of_id;
  std::unordered_map<std::uint32_t, int> line_of_id;
  for (const auto& entry : labels) {
    const YAML::Node& key = entry.first;
    const YAML::Node& value = entry.second;
    std::uint32_t id = 0;
    if (!key.IsScalar() || !parseId(key.Scalar(), id))
      fail(source, key, "labels: key " + (key.IsScalar() ? "'" + key.Scalar() + "'" : typeName(key)) +
                            " is not a label id; expected a decimal integer in [0, " +
                            std::to_string(std::numeric_limits<std::uint32_t>::max()) + "]");
    if (const auto seen = line_of_id.find(id); seen != line_of_id.end())
      fail(source, key, "labels: id " + std::to_string(id) + " is listed twice (first at line " +
                            std::to_string(seen->second) + "); expected each id once");
    if (!value.IsScalar())
      fail(source, key, "labels: " + std::to_string(id) + " is " + typeName(value) +
                              "; expected a class name, one of [" + joined(names) + "]");
    const auto name = index_of_name.find(value.Scalar());
    if (name == index_of_name.end())
      fail(source, key, "labels: " + std::to_string(id) + ": '" + value.Scalar() +
                              "' is not in classes; expected one of [" + joined(names) + "]");
    class_of_id.emplace(id, name->second);
    line_of_id.emplace(id, lineOf(key));
  }
  return class_of_id;
}

} // namespace

LabelMap
LabelMap::fromFile(const std::string& path)
{
  return fromString(readTextFile(path, "label map"), path);
}

LabelMap
LabelMap::fromString(const std::string& yaml_text, const std::string& source_name)
{
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  }
  catch (const YAML::Exception& e) {
    PCL_TERRAIN_THROW(InvalidParameter,
                      where(source_name, e.mark) << ": invalid YAML: " << e.msg);
  }
  if (root.IsNull())
    PCL_TERRAIN_THROW(InvalidParameter,
                      source_name << ": empty label map; expected the keys 'classes' and 'labels'");
  if (!root.IsMap())
    fail(source_name, root, std::string("the document is ") + typeName(root) +
                                "; expected a map with the keys 'classes' and 'labels'");

  // A default-constructed YAML::Node counts as defined (null), so presence is tracked apart.
  YAML::Node classes_key;
  YAML::Node classes;
  YAML::Node labels_key;
  YAML::Node labels;
  bool has_classes = false;
  bool has_labels = false;
  for (const auto& entry : root) {
    const YAML::Node& key = entry.first;
    const std::string name = key.IsScalar() ? key.Scalar() : typeName(key);
    if (name != "classes" && name != "labels")
      fail(source_name, key, "unknown key '" + name + "'; expected 'classes' or 'labels'");
    bool& present = name == "classes" ? has_classes : has_labels;
    if (present)
      fail(source_name, key, "key '" + name + "' is given twice; expected it once");
    present = true;
    (name == "classes" ? classes_key : labels_key) = key;
    (name == "classes" ? classes : labels) = entry.second;
  }
  if (!has_classes)
    fail(source_name, root, "missing key 'classes'; a label map needs 'classes' and 'labels'");
  if (!has_labels)
    fail(source_name, root, "missing key 'labels'; a label map needs 'classes' and 'labels'");

  LabelMap map;
  map.class_names_ = parseClasses(source_name, classes_key, classes);
  map.class_of_id_ = parseLabels(source_name, labels_key, labels, map.class_names_);
  map.source_ = source_name;
  return map;
}

LabelMap
LabelMap::builtin(const std::string& name)
{
  for (const auto& [map_name, text] : detail::embeddedLabelMaps())
    if (name == map_name)
      return fromString(text, name + builtin_suffix);
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::LabelMap::builtin] label map '"
                                          << name << "' is not built in; expected one of "
                                          << joined(builtinNames()));
}

std::vector<std::string>
LabelMap::builtinNames()
{
  std::vector<std::string> names;
  for (const auto& entry : detail::embeddedLabelMaps())
    names.emplace_back(entry.first);
  std::sort(names.begin(), names.end());
  return names;
}

LabelMap
LabelMap::resolve(const std::string& name_or_path)
{
  const std::vector<std::string> names = builtinNames();
  if (name_or_path.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::LabelMap::resolve] label map = ''; "
                                        "expected a built-in name ("
                                            << joined(names) << ") or a YAML file");
  if (std::find(names.begin(), names.end(), name_or_path) != names.end())
    return builtin(name_or_path);
  const std::filesystem::path path(name_or_path);
  std::error_code error;
  const std::string extension = path.extension().string();
  if (std::filesystem::exists(path, error) || name_or_path.find('/') != std::string::npos ||
      extension == ".yaml" || extension == ".yml")
    return fromFile(name_or_path);
  PCL_TERRAIN_THROW(InvalidParameter, "[pcl_terrain::io::LabelMap::resolve] label map '"
                                          << name_or_path
                                          << "' is neither a built-in map nor a file; expected one of "
                                          << joined(names) << " or the path of a YAML label map");
}

int
LabelMap::classIndex(const std::string& class_name) const
{
  const auto it = std::find(class_names_.begin(), class_names_.end(), class_name);
  return it == class_names_.end() ? no_class : static_cast<int>(it - class_names_.begin());
}

} // namespace pcl_terrain::io
