// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

namespace pcl_terrain {

/** \brief The intensity features shared by terrain cells (Eq. 4.4) and objects (Eq. 6.11).
 * \ingroup features
 */
struct IntensityStatistics {
  float min{0.0f};    ///< I_min
  float max{0.0f};    ///< I_max
  float range{0.0f};  ///< I_r = I_max − I_min
  float mean{0.0f};   ///< I_μ
  float median{0.0f}; ///< I_m, the mean of the two middle values for an even count
  float sigma{0.0f};  ///< I_σ, the population deviation (divided by N): 0 for one value
};

/** \brief The statistics of a non-empty set of intensities.
 * \param[in,out] values the intensities, reordered (the median is found in place)
 * \note Precondition: values is not empty (callers check that their cell or cluster has points).
 * \ingroup features
 */
IntensityStatistics
intensityStatistics(std::vector<float>& values);

} // namespace pcl_terrain
