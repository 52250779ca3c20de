// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/terrain_classes.h>

#include <map>

namespace pcl_terrain {

Rgb
classColour(const std::string& name, int index)
{
  static const std::map<std::string, Rgb> known{
      {"asphalt", {110, 110, 110}},    {"cobblestones", {40, 90, 220}}, {"grass", {40, 170, 40}},
      {"gravel", {230, 210, 40}},      {"tiles", {235, 130, 40}},       {"obstacle", {220, 30, 30}},
      {"road", {110, 110, 110}},       {"sidewalk", {235, 130, 40}},    {"parking", {170, 120, 200}},
      {"terrain", {150, 190, 80}},     {"vegetation", {20, 110, 30}},   {"concrete", {190, 190, 190}},
      {"dirt", {150, 100, 50}},        {"mud", {100, 70, 40}},          {"puddle", {40, 200, 220}},
      {"rubble", {200, 170, 130}}};
  if (const auto it = known.find(name); it != known.end())
    return it->second;
  static const std::array<Rgb, 6> palette{
      {{141, 211, 199}, {190, 186, 218}, {251, 128, 114}, {128, 177, 211}, {253, 180, 98}, {252, 205, 229}}};
  return palette[static_cast<std::size_t>(index < 0 ? 0 : index) % palette.size()];
}

} // namespace pcl_terrain
