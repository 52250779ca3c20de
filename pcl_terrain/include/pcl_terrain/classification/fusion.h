// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/classification/random_forest.h>

#include <vector>

namespace pcl_terrain {

/** \brief Class probabilities of the cells of one grid from one sensor.
 * \details `values` has one row per grid cell and one column per class; a row is meaningful only
 * where `seen` is true (the sensor had enough data for that cell: ≥ 10 points for the LiDAR, a
 * patch of ≥ 200 px with a minimum side ≥ 10 px for the camera, §4.6).
 * \ingroup classification
 */
struct CellProbabilities {
  FeatureMatrix values;
  std::vector<bool> seen;
};

/** \brief How LiDAR and camera probabilities are combined (§4.5). */
enum class FusionMethod {
  weighted_sum, ///< p_k = (1 − k) p_scan + k p_image (Eq. 4.11)
  maximum       ///< p_max ∝ max(p_scan, p_image), normalized to sum 1 (Eq. 4.12)
};

/** \brief Fuses per-cell LiDAR and camera probabilities (§4.5).
 * \details A cell seen by both sensors gets the fused distribution, a cell seen by one sensor that
 * sensor's distribution, and a cell seen by none the uniform 1/K. Either input may be empty
 * (no rows): that sensor then sees no cell.
 * \param[in] scan LiDAR probabilities p_scan
 * \param[in] image camera probabilities p_image
 * \param[in] method weighted sum or normalized maximum
 * \param[in] k weight of the camera in the weighted sum, in [0, 1] (default 0.5, §4.6)
 * \param[in] cells number of grid cells (rows of the result)
 * \param[in] classes number of classes K
 * \return one row per cell, each summing to 1, with `seen` = seen by either sensor
 * \throws InvalidParameter for k outside [0, 1] or classes < 1
 * \throws InvalidInput if a non-empty input has other dimensions than cells × classes
 * \ingroup classification
 */
CellProbabilities
fuseCellProbabilities(const CellProbabilities& scan,
                      const CellProbabilities& image,
                      FusionMethod method,
                      float k,
                      int cells,
                      int classes);

} // namespace pcl_terrain
