// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Which LiDAR cell features a model is trained on: the 11 of Eq. 4.4, optionally with
 * range- and incidence-normalized intensities and the neighbourhood context.
 * \details Every set starts with the 11 columns of lidar_feature_names, under those names (so the
 * CRF's appearance finds I_mean, I_median and h_max by name in any of them); a context set appends
 * lidar_context_feature_names, a wide set then lidar_wide_context_feature_names. The name a model
 * file records is lidarFeatureSetName():
 * | name | columns |
 * | --- | --- |
 * | `lidar` | Eq. 4.4 as in the dissertation (LidarFeatureExtractor) |
 * | `lidar_normalized` | Eq. 4.4 on normalized intensities (normalizedIntensity()) |
 * | `lidar_context` | Eq. 4.4 + context (LidarContextExtractor) |
 * | `lidar_context_normalized` | both |
 * | `lidar_context_wide` | Eq. 4.4 + context + the wide window (LidarContextExtractor::computeWide()) |
 * \ingroup features
 */
struct LidarFeatureSet {
  bool normalized_intensity{false}; ///< intensities divided by the range and incidence falloff before the statistics
  bool context{false};              ///< the neighbourhood columns appended
  bool wide_context{false};         ///< the wide window's columns appended after them (needs context)

  bool
  operator==(const LidarFeatureSet& other) const
  {
    return normalized_intensity == other.normalized_intensity && context == other.context &&
           wide_context == other.wide_context;
  }
};

/** \brief The names of the LiDAR feature sets, the dissertation's first. */
inline constexpr std::array<const char*, 5> lidar_feature_set_names{"lidar", "lidar_normalized", "lidar_context",
                                                                    "lidar_context_normalized", "lidar_context_wide"};

/** \brief The LiDAR feature set `pcl_terrain train` uses for clouds and drives when no `-f` is
 * given: the best of the ablation in docs/results-cellwise.md ("LiDAR features and forests beyond
 * the dissertation"). */
inline constexpr const char* recommended_lidar_feature_set = "lidar_context_wide";

/** \brief The name of a set (see LidarFeatureSet); a wide set without context, which has none,
 * is named as if it had context. */
std::string
lidarFeatureSetName(const LidarFeatureSet& set);

/** \brief Whether `name` is one of lidar_feature_set_names. */
bool
isLidarFeatureSet(const std::string& name);

/** \brief The set a name says (the inverse of lidarFeatureSetName()).
 * \param[in] name e.g. a model's feature set
 * \param[in] source where the name came from (a model file, an option), for the message
 * \throws InvalidInput naming `source` and the name if it is not a LiDAR feature set
 */
LidarFeatureSet
lidarFeatureSetFromName(const std::string& name, const std::string& source);

/** \brief The column names of a set, in order: lidar_feature_names, then (with context)
 * lidar_context_feature_names, then (wide) lidar_wide_context_feature_names. */
std::vector<std::string>
lidarFeatureSetColumns(const LidarFeatureSet& set);

} // namespace pcl_terrain
