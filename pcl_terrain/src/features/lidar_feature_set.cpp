// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/common/error.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/features/lidar_context_features.h>
#include <pcl_terrain/features/lidar_feature_set.h>

#include <algorithm>

namespace pcl_terrain {

std::string
lidarFeatureSetName(const LidarFeatureSet& set)
{
  return std::string(set.context ? "lidar_context" : "lidar") + (set.normalized_intensity ? "_normalized" : "");
}

bool
isLidarFeatureSet(const std::string& name)
{
  return std::find(lidar_feature_set_names.begin(), lidar_feature_set_names.end(), name) != lidar_feature_set_names.end();
}

LidarFeatureSet
lidarFeatureSetFromName(const std::string& name, const std::string& source)
{
  for (const bool context : {false, true})
    for (const bool normalized : {false, true})
      if (lidarFeatureSetName({normalized, context}) == name)
        return {normalized, context};
  PCL_TERRAIN_THROW(InvalidInput, source << ": feature set '" << name
                                         << "' is not a LiDAR feature set; expected lidar, lidar_normalized, "
                                            "lidar_context or lidar_context_normalized");
}

std::vector<std::string>
lidarFeatureSetColumns(const LidarFeatureSet& set)
{
  std::vector<std::string> columns(lidar_feature_names.begin(), lidar_feature_names.end());
  if (set.context)
    columns.insert(columns.end(), lidar_context_feature_names.begin(), lidar_context_feature_names.end());
  return columns;
}

} // namespace pcl_terrain
