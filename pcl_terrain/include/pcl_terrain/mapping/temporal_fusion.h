// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/polygon.h>
#include <pcl_terrain/mapping/cell_projection.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Parameters of TemporalFusion (§6.3.2). */
struct TemporalFusionParameters {
  /** \brief Class priors p(y) of Eq. 6.4, one per terrain class, each in (0, 1), summing to 1;
   * empty: uniform 1/K. */
  std::vector<float> class_priors;
  /** \brief Priors of the object classes (§6.6); empty: uniform 1/M. */
  std::vector<float> object_priors;
  /** \brief Clamping: no map probability falls below this, so that a cell can still change its
   * mind (as OctoMap bounds its log-odds; for K = 2, 0.03 keeps p in [0.03, 0.97]). 0, the
   * default, is Eq. 6.4–6.6 unbounded as in §6.3.2. In [0, 1/K). */
  float min_probability{0.0f};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name.
   * \param[in] classes K, \param[in] object_classes M */
  void
  validate(int classes, int object_classes, const std::string& prefix = "") const;
};

/** \brief Eq. 6.4–6.6 on one cell: p(y | x_1:t) ∝ (1 + (1 − p_t)/p_t · (1 − p_t−1)/p_t−1 ·
 * p(y)/(1 − p(y)))⁻¹, normalized over the K classes, then clamped to min_probability.
 * \details A previous distribution of NaN (no data) is taken as the prior, so the first update
 * stores the measurement itself. Measurement probabilities are kept in [1e-6, 1 − 1e-6]: a forest
 * probability of exactly 0 or 1 would otherwise make 0 · ∞ of the odds (a numerical guard, far
 * below any clamping). Clamping raises every class below the bound to it and scales the others so
 * that the column still sums to 1.
 * \param[in,out] cell K probabilities p(y | x_1:t−1) → p(y | x_1:t)
 * \param[in] measurement p(y | x_t), K values summing to 1
 * \param[in] prior p(y), K values in (0, 1)
 * \param[in] min_probability the clamping bound, in [0, 1/K)
 * \ingroup mapping
 */
void
bayesUpdate(Eigen::Ref<Eigen::VectorXf> cell,
            const Eigen::Ref<const Eigen::VectorXf>& measurement,
            const Eigen::Ref<const Eigen::VectorXf>& prior,
            float min_probability);

/** \brief The temporal update of a TerrainMap (§6.3.2, Eq. 6.4–6.6, after Wurm et al. 2013):
 * each observed map cell combines its stored p(y | x_1:t−1) with this frame's p(y | x_t).
 * \details update() takes a MapObservation (CellProjector: the cell-wise, fused or Eq. 6.7
 * distribution of the grid, projected) and counts an observation per cell; updateObjects() does
 * the same for the object layer on the map cells whose centre lies in an object's footprint
 * (§6.6), with the object priors and without clamping. Both stamp the cells they change.
 * \code
 * pcl_terrain::TemporalFusion fusion(parameters, map.classCount(), map.objectClassCount());
 * fusion.update(map, projector.project(geometry, map_T_ground, p, classified, map), stamp_s);
 * fusion.updateObjects(map, footprint_in_map, object_probabilities, stamp_s);
 * \endcode
 * \note Const and stateless after construction.
 * \ingroup mapping
 */
class TemporalFusion {
public:
  /** \brief \throws InvalidParameter as TemporalFusionParameters::validate() */
  TemporalFusion(const TemporalFusionParameters& parameters, int classes, int object_classes = 0);

  /** \brief Updates the terrain layer of the observed cells (Eq. 6.4–6.6).
   * \param[in,out] map the map the observation was projected onto (same size since)
   * \param[in] observation its cells and distributions
   * \param[in] stamp_s time of the frame, seconds
   * \throws InvalidInput if the map's classes are not this fusion's, or an observation cell lies
   * outside the map */
  void
  update(TerrainMap& map, const MapObservation& observation, double stamp_s) const;

  /** \brief Updates the object layer of the cells whose centre lies in `footprint` (§6.6),
   * growing the map to cover it.
   * \param[in] footprint the object's footprint polygon in the map frame, at least 3 vertices
   * \param[in] probabilities the object's class distribution, M values summing to 1
   * \throws InvalidInput for a map without the M object classes, a footprint of fewer than 3
   * finite vertices, or a distribution of the wrong size, negative or not summing to 1 */
  void
  updateObjects(TerrainMap& map, const Polygon2f& footprint, const Eigen::VectorXf& probabilities, double stamp_s) const;

  /** \brief p(y) in use (uniform when none was given). */
  const Eigen::VectorXf&
  classPriors() const
  {
    return class_priors_;
  }
  /** \brief Object priors in use. */
  const Eigen::VectorXf&
  objectPriors() const
  {
    return object_priors_;
  }

private:
  Eigen::VectorXf class_priors_;
  Eigen::VectorXf object_priors_;
  float min_probability_;
};

} // namespace pcl_terrain
