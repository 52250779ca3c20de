// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>

#include <string>

namespace pcl_terrain {

/** \brief Parameters of ElevationFilter (§6.4). */
struct ElevationFilterParameters {
  /** \brief Observed heights below this are "almost zero" (§6.4): the Kalman update runs even
   * when |h − z_max| > σ_h, so that a cell forgets an obstacle that left, metres (0.05, ours:
   * a third of the obstacle height). */
  float reset_height{0.05f};
  /** \brief τ: a cell with h > τ holds an obstacle (Eq. 6.9), metres (0.15, the grid's, §4.6). */
  float obstacle_height{0.15f};
  /** \brief Floor of σ_z², m² (1e-4, i.e. 1 cm, ours): a plane fitted to noiseless points has
   * variance 0, which would freeze every height after its first observation. */
  float min_variance{1e-4f};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief A cell's height estimate h and its variance σ_h²; NaN: none yet. */
struct HeightEstimate {
  float height;   ///< metres above the ground plane
  float variance; ///< m²
};

/** \brief The per-cell rule of §6.4 (Kleiner & Dornhege 2007, with the dissertation's reset).
 * \details Without an estimate: h = z, σ_h² = σ_z². When |h − z| > σ_h and z ≥ reset_height, no
 * Kalman update: h = max(h, z), and σ_h² = σ_z² when h was raised to z (the new height rests on
 * this one observation), unchanged otherwise. Else the Kalman update
 * h ← (σ_z² h + σ_h² z) / (σ_h² + σ_z²), σ_h² ← σ_h² σ_z² / (σ_h² + σ_z²).
 * \param[in] estimate the cell's estimate so far
 * \param[in] z the observed height z_max, metres
 * \param[in] variance σ_z², m², > 0
 * \param[in] reset_height below it the Kalman update runs regardless
 * \ingroup mapping
 */
HeightEstimate
updateHeight(const HeightEstimate& estimate, float z, float variance, float reset_height);

/** \brief Elevation mapping (§6.4): per map cell, the height z_max of this frame's points in it
 * (ground frame: height above the tracked plane) and σ_z² of the plane tracker update h and σ_h²
 * by updateHeight().
 * \code
 * pcl_terrain::ElevationFilter elevation;
 * // columns: x, y in the map frame and the point's height above the ground plane
 * elevation.update(map, points, frame.ground.height_variance, stamp_s);
 * const bool blocked = elevation.isObstacle(map, cell);
 * \endcode
 * \note Const and stateless after construction.
 * \ingroup mapping
 */
class ElevationFilter {
public:
  /** \brief \throws InvalidParameter as ElevationFilterParameters::validate() */
  explicit ElevationFilter(const ElevationFilterParameters& parameters = ElevationFilterParameters());

  /** \brief Updates the heights of the map cells this frame's points fall in, growing the map
   * to cover them.
   * \param[in,out] map the map
   * \param[in] points 3 × N: map-frame x, y (metres) and height above the ground plane; columns
   * with a non-finite value are skipped (no return)
   * \param[in] height_variance σ_z² of this frame's plane, m² (GroundPlaneEstimate::height_variance),
   * raised to min_variance
   * \param[in] stamp_s time of the frame, seconds
   * \throws InvalidInput for a negative or non-finite height_variance, or as TerrainMap::grow() */
  void
  update(TerrainMap& map, const Eigen::Ref<const Eigen::Matrix3Xf>& points, float height_variance, double stamp_s) const;

  /** \brief Whether a cell's height exceeds τ (false without data). */
  bool
  isObstacle(const TerrainMap& map, int cell) const
  {
    return map.heights()[cell] > parameters_.obstacle_height;
  }

  /** \brief The parameters. */
  const ElevationFilterParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  ElevationFilterParameters parameters_;
};

} // namespace pcl_terrain
