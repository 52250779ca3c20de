// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/localization/localization_observation.h>
#include <pcl_terrain/localization/particle.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Parameters of ParticleWeighting (§6.5.1). */
struct ParticleWeightingParameters {
  /** \brief κ of w = κ w_t + (1 − κ) w_h, in [0, 1] (0.5, §6.7). */
  double kappa{0.5};
  /** \brief τ: a map cell with height h > τ is occupied (Eq. 6.9), metres (0.15, the grid's
   * obstacle height, §4.6). */
  float obstacle_height{0.15f};
  /** \brief λ: the share of the object weight w_o in w = (1 − λ)(κ w_t + (1 − κ) w_h) + λ w_o,
   * used when the map has an object layer and the frame object cells, in [0, 1] (0.25, ours:
   * §6.6 leaves the combination open). */
  double object_share{0.25};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief The parts of one particle's importance weight (§6.5.1). */
struct MeasurementWeights {
  double terrain{0.0};  ///< w_t of Eq. 6.8; 0 without terrain cells
  double height{0.0};   ///< w_h of Eq. 6.10; 0 without occupied cells
  double objects{0.0};  ///< w_o, Eq. 6.8 over the object layer; 0 without object cells
  double combined{1.0}; ///< w: the shares of the terms present, renormalized; 1 when none is
};

/** \brief Importance weights of particles against a prior TerrainMap (§6.5.1, Eq. 6.8–6.10).
 * \details For a particle at pose s, each observed cell centre c is projected to s ⊕ c and
 * looked up in the map cell i(j) under it:
 * - w_t = |I_t|⁻¹ Σ_{j∈I_t} p_{i(j)}(y_j) (Eq. 6.8), with p = 1/K for a map cell without terrain
 *   data or off the map (the map tells nothing there);
 * - w_h = |I_h|⁻¹ Σ_{j∈I_h} H_j, H_j = 1 if h_{i(j)} > τ, else 0 (Eq. 6.9–6.10; a cell without
 *   a height is not occupied);
 * - w_o as Eq. 6.8 over the object layer (§6.6), p = 1/M where it has no data.
 *
 * w = κ w_t + (1 − κ) w_h (§6.5.1), and with objects (1 − λ)(κ w_t + (1 − κ) w_h) + λ w_o. A
 * term whose cell set is empty is left out and the others' shares are renormalized (a common
 * factor of all particles, which the normalization of the weights removes anyway); w = 1 for a
 * frame that gives no term with a share.
 *
 * The constructor copies the map into flat lookup tables (NaN replaced as above, occupancy as one
 * byte per cell); setObservation() converts the cell centres to map-cell units once per frame, so
 * that weigh() is a loop over the observed cells with a multiply-add, a floor and a load each,
 * without allocation.
 * \code
 * pcl_terrain::ParticleWeighting weighting(map);
 * weighting.setObservation(makeLocalizationObservation(grid, labels, robot_T_ground));
 * for (pcl_terrain::Particle& particle : particles)
 *   particle.weight *= weighting.weigh(particle.pose()).combined;
 * \endcode
 * \note weigh() is const and may run on several threads for one observation.
 * \ingroup localization
 */
class ParticleWeighting {
public:
  /** \brief Copies the map's layers into lookup tables.
   * \throws InvalidParameter as ParticleWeightingParameters::validate() */
  explicit ParticleWeighting(const TerrainMap& map,
                             const ParticleWeightingParameters& parameters = ParticleWeightingParameters());

  /** \brief Sets the frame's observation for the following weigh() calls; its object cells are
   * ignored when the map has no object layer.
   * \throws InvalidInput for labels not one per cell or outside the map's classes, or
   * non-finite cell centres; the previous observation is then kept */
  void
  setObservation(const LocalizationObservation& observation);

  /** \brief The weights of a particle at `pose` (map frame) for the current observation. */
  MeasurementWeights
  weigh(const Pose2d& pose) const;

  /** \brief The parameters. */
  const ParticleWeightingParameters&
  parameters() const
  {
    return parameters_;
  }

private:
  /** Cell centres in map-cell units and, for labelled cells, the offset of the label's entry. */
  struct CellSet {
    std::vector<float> u, v;
    std::vector<std::int32_t> label;
    void
    assign(const Eigen::Matrix2Xf& cells, const std::vector<int>* labels, float inverse_resolution);
  };

  /** The cell under pose ⊕ (u, v) of each cell of `cells`, or -1 off the map, passed to `use`. */
  template <typename UseCell>
  void
  forEachMapCell(const Pose2d& pose, const CellSet& cells, UseCell use) const;

  ParticleWeightingParameters parameters_;
  Eigen::Vector2d origin_;
  double inverse_resolution_;
  int size_x_, size_y_;
  int classes_, object_classes_;
  std::vector<float> terrain_table_;   // K per cell, cell-major
  std::vector<float> object_table_;    // M per cell, cell-major; empty without an object layer
  std::vector<std::uint8_t> occupied_; // h > τ per cell
  CellSet terrain_cells_, occupied_cells_, object_cells_;
};

} // namespace pcl_terrain
