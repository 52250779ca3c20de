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
  const bool context = set.context || set.wide_context;
  return std::string(context ? "lidar_context" : "lidar") + (set.wide_context ? "_wide" : "") +
         (set.normalized_intensity ? "_normalized" : "");
}

bool
isLidarFeatureSet(const std::string& name)
{
  return std::find(lidar_feature_set_names.begin(), lidar_feature_set_names.end(), name) != lidar_feature_set_names.end();
}

LidarFeatureSet
lidarFeatureSetFromName(const std::string& name, const std::string& source)
{
  if (isLidarFeatureSet(name))
    for (const bool wide : {false, true})
      for (const bool context : {false, true})
        for (const bool normalized : {false, true})
          if (lidarFeatureSetName({normalized, context, wide}) == name)
            return {normalized, context || wide, wide};
  PCL_TERRAIN_THROW(InvalidInput, source << ": feature set '" << name
                                         << "' is not a LiDAR feature set; expected lidar, lidar_normalized, "
                                            "lidar_context, lidar_context_normalized or lidar_context_wide");
}

std::vector<std::string>
lidarFeatureSetColumns(const LidarFeatureSet& set)
{
  std::vector<std::string> columns(lidar_feature_names.begin(), lidar_feature_names.end());
  if (set.context || set.wide_context)
    columns.insert(columns.end(), lidar_context_feature_names.begin(), lidar_context_feature_names.end());
  if (set.wide_context)
    columns.insert(columns.end(), lidar_wide_context_feature_names.begin(), lidar_wide_context_feature_names.end());
  return columns;
}

} // namespace pcl_terrain
