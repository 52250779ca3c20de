// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/common/parameter_check.h>
#include <pcl_terrain/common/terrain_classes.h>
#include <pcl_terrain/io/terrain_raster_map.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::io {

TerrainMap
terrainMapOfRaster(const TerrainRaster& raster, const std::vector<std::string>& class_names, double resolution_m)
{
  constexpr const char* where = "pcl_terrain::io::terrainMapOfRaster";
  check::greater(where, "resolution_m", resolution_m, 0.0);
  if (class_names.empty())
    PCL_TERRAIN_THROW(InvalidParameter, "[" << where << "] no class names; expected the map's classes");
  std::vector<int> map_class; // raster class → map class or no_class
  for (const std::string& name : raster.class_names) {
    const auto found = std::find(class_names.begin(), class_names.end(), name);
    map_class.push_back(found == class_names.end() ? no_class : static_cast<int>(found - class_names.begin()));
  }
  if (std::all_of(map_class.begin(), map_class.end(), [](int c) { return c == no_class; }))
    PCL_TERRAIN_THROW(InvalidInput, "[" << where << "] the terrain raster shares no class with the "
                                        << class_names.size() << " map classes; expected at least one");

  TerrainMapParameters parameters;
  parameters.class_names = class_names;
  parameters.resolution = resolution_m;
  const TerrainMap::Length extent(raster.classes.cols * raster.resolution_m, raster.classes.rows * raster.resolution_m);
  const TerrainMap::Size size = (extent / resolution_m).ceil().cast<int>().max(1);
  TerrainMap map(parameters, raster.origin_m, size);
  map.classProbabilities().setZero();
  for (auto it = map.begin(); it != map.end(); ++it) {
    const TerrainMap::Position centre = map.position(*it);
    const int truth = raster.classAt(centre.x(), centre.y());
    const int label = truth == no_class ? no_class : map_class[static_cast<std::size_t>(truth)];
    if (label == no_class) {
      map.classProbabilities().col(it.linearIndex()).setConstant(std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    map.classProbabilities()(label, it.linearIndex()) = 1.0f;
    map.observations()[it.linearIndex()] = 1;
  }
  return map;
}

} // namespace pcl_terrain::io
