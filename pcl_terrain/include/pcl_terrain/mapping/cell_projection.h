// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/feature_matrix.h>
#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/mapping/terrain_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_terrain {

/** \brief Class probabilities of the cells of a grid: one row per cell, one column per class
 * (classifier output passes as it is). */
using ProbabilityMatrix = FeatureMatrix;

/** \brief How grid cells are entered into map cells. */
enum class ProjectionMethod {
  clipped_area, ///< weights A_j^i / A_i of every overlap, by Sutherland–Hodgman clipping (Eq. 6.1–6.3)
  centre_point  ///< each grid cell counts once for the map cell under its centre (the simpler rule)
};

/** \brief One frame's classification entered into map cells: what Eq. 6.1–6.2 give the cells
 * the grid covers, ready for TemporalFusion::update().
 * \ingroup mapping
 */
struct MapObservation {
  std::vector<int> cells;        ///< linear indices of the map cells covered, ascending
  Eigen::MatrixXf probabilities; ///< K × cells.size(): p(Y_i^M = y) of Eq. 6.1–6.2, columns sum to 1
  std::vector<float> coverage;   ///< Σ_j A_j^i / A_i per cell (centre_point: grid cells counted)
};

/** \brief Projects the classified cells of a terrain grid onto a TerrainMap (§6.3.1, Fig. 6.2).
 * \details Each classified grid cell G_j is the quadrilateral of its corners (ground frame,
 * z = 0) taken into the map frame by `map_T_ground` and dropped onto the map's xy plane. For
 * every map cell M_i it overlaps, the sectional area A_j^i is the shoelace area (Eq. 6.3) of
 * the quadrilateral clipped against M_i by Sutherland–Hodgman, and
 * p(Y_i^M = y) = η Σ_j (A_j^i / A_i) p(Y_j^G = y) with η normalizing over y (Eq. 6.1–6.2).
 * Overlaps below 1e-6 of a cell's area are rounding where grid and map edges coincide and are
 * skipped. The map grows first to cover every projected cell. Clipping is done in coordinates
 * relative to the covered window, so that it stays exact far from the map's origin.
 * \code
 * pcl_terrain::CellProjector projector;
 * const Eigen::Isometry3d map_T_ground = world_T_lidar * frame.grid.groundFromSensor().inverse().cast<double>();
 * const MapObservation seen = projector.project(frame.grid.geometry(), map_T_ground, probabilities, classified, map);
 * fusion.update(map, seen, stamp_s);
 * \endcode
 * \note Stateless and const: one projector may serve several threads (on different maps).
 * \ingroup mapping
 */
class CellProjector {
public:
  /** \brief \param[in] method clipped areas (§6.3.1, default) or the centre-point rule */
  explicit CellProjector(ProjectionMethod method = ProjectionMethod::clipped_area) : method_(method) {}

  /** \brief Enters one grid's probabilities into map cells, growing the map as needed.
   * \param[in] grid the grid's extent and cell size (ground frame)
   * \param[in] map_T_ground the ground frame of this frame in the map frame
   * \param[in] probabilities one row per grid cell (rows · cols), one column per map class
   * \param[in] classified per grid cell: whether it takes part (classified, not an obstacle)
   * \param[in,out] map grown to cover the projected cells; its data is not changed
   * \return the covered map cells and their distributions (indices valid for the grown map)
   * \throws InvalidInput for a probability matrix or mask of the wrong size, a row of a
   * classified cell that is negative, not finite or sums to 0, or a non-finite pose
   * \throws InvalidInput as TerrainMap::grow() when the map would exceed its size limit
   */
  MapObservation
  project(const GridGeometry& grid,
          const Eigen::Isometry3d& map_T_ground,
          const ProbabilityMatrix& probabilities,
          const std::vector<bool>& classified,
          TerrainMap& map) const;

  /** \brief The method. */
  ProjectionMethod
  method() const
  {
    return method_;
  }

private:
  ProjectionMethod method_;
};

/** \brief `clipped_area` or `centre_point`. */
const char*
projectionMethodName(ProjectionMethod method);

/** \brief Parses projectionMethodName(). \throws InvalidParameter for another name */
ProjectionMethod
projectionMethodFromName(const std::string& name);

} // namespace pcl_terrain
