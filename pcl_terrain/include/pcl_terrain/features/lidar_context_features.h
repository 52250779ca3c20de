// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/common/feature_matrix.h>
#include <pcl_terrain/features/lidar_cell_features.h>
#include <pcl_terrain/grid/terrain_grid.h>

#include <array>
#include <vector>

namespace pcl_terrain {

/** \brief Number of neighbourhood columns of LidarContextExtractor. */
inline constexpr int lidar_context_feature_count = 16;

/** \brief Column names of the neighbourhood features, in the order LidarContextExtractor writes them. */
inline constexpr std::array<const char*, lidar_context_feature_count> lidar_context_feature_names{
    "step_front",    "step_back",     "step_left",    "step_right",   "step_max",      "step_min",
    "ring1_count",   "ring1_dh_mean", "ring1_h_sigma", "ring1_i_mean", "ring1_i_sigma", "ring2_count",
    "ring2_dh_mean", "ring2_h_sigma", "ring2_i_mean", "ring2_i_sigma"};

/** \brief Number of wide-window columns of LidarContextExtractor::computeWide(). */
inline constexpr int lidar_wide_context_feature_count = 5;

/** \brief Column names of the wide-window features, in the order LidarContextExtractor::computeWide() writes them. */
inline constexpr std::array<const char*, lidar_wide_context_feature_count> lidar_wide_context_feature_names{
    "wide_fill", "wide_obstacle_fraction", "wide_dh_median", "wide_dh_low", "wide_di_median"};

/** \brief Half side of the wide window of LidarContextExtractor::computeWide(), metres: a square of
 * 2 m × 2 m about the cell reaches a kerb, a parked car or a lot's edge a metre away. */
inline constexpr float lidar_wide_context_radius_m = 1.0f;

/** \brief The neighbourhood of each non-empty cell of a terrain grid: height steps to its
 * neighbours and height and intensity statistics of the two rings around it.
 * \details Beyond the dissertation (§4.3.3 describes each cell alone): a kerb between road and
 * sidewalk is a step of ~0.1 m between adjacent cells that neither cell's own features show.
 * Per cell c with mean point height m(c) (the mean of its points' heights above ground, not
 * h_max, so that one high point does not make a step) and mean intensity I_μ(c):
 * - `step_front`, `step_back`, `step_left`, `step_right`: m(n) − m(c) to the cell one row ahead
 *   (+x), behind, one column to the left (+y) and to the right; a kerb 0.12 m up ahead of a road
 *   cell gives step_front = +0.12.
 * - `step_max`, `step_min`: the largest and smallest m(n) − m(c) over the 8 neighbours.
 * - for ring k = 1 (the 8 cells at Chebyshev distance 1) and k = 2 (the 16 cells at distance 2):
 *   `ringk_count` (non-empty cells of the ring), `ringk_dh_mean` (mean of m(n), minus m(c)),
 *   `ringk_h_sigma` (population deviation of m(n)), `ringk_i_mean` and `ringk_i_sigma` (mean and
 *   population deviation of the ring's I_μ).
 * A neighbour is any non-empty cell (obstacles included: a wall beside the cell is context too).
 * **Missing neighbours** (empty or outside the grid) are left out; when a step's neighbour is
 * missing the step is 0 (no step seen), and a ring without any non-empty cell has count 0,
 * dh_mean 0, h_sigma 0, i_mean = the cell's own I_μ and i_sigma 0. So every value is finite, and
 * the count columns tell the forest where the context is thin.
 * \code
 * pcl_terrain::LidarContextExtractor context;
 * pcl_terrain::FeatureMatrix columns;   // one row per features.cells entry
 * context.compute(grid, features, columns);
 * \endcode
 * \note Not thread-safe (scratch buffers): one extractor per thread.
 * \ingroup features
 */
class LidarContextExtractor {
public:
  /** \brief Computes the context columns.
   * \param[in] grid the grid the features were computed on
   * \param[in] features its cell features (LidarFeatureExtractor; their I_μ is the ring intensity)
   * \param[out] context features.cells.size() rows × lidar_context_feature_count, fully overwritten
   * \throws InvalidInput if the features name a cell outside the grid or an empty cell
   */
  void
  compute(const TerrainGrid& grid, const LidarCellFeatures& features, FeatureMatrix& context);

  /** \brief Computes the wide-window columns (feature set `lidar_context_wide`), beyond the
   * dissertation: the cell against a robust local ground level and surface over the square of
   * half side lidar_wide_context_radius_m (r = max(1, round(radius / cell size)) cells, so
   * (2r + 1)² − 1 neighbours) about it. With m(c) and I_μ(c) as in compute(), over the window's
   * non-empty cells W and its non-empty non-obstacle cells G (the ground):
   * - `wide_fill`: |W| / ((2r + 1)² − 1), how much of the window the scanner sees;
   * - `wide_obstacle_fraction`: obstacle cells of W / |W| (parked cars beside a parking bay);
   * - `wide_dh_median`: m(c) − median of m over G (a sidewalk sits above the road around it);
   * - `wide_dh_low`: m(c) − lower quartile of m over G (the lowest surface near, e.g. the road);
   * - `wide_di_median`: I_μ(c) − median of I_μ over G.
   * Quantiles are the nearest-rank ones (element ⌊q·(n − 1)⌋ of the sorted values). An empty
   * window or ground gives 0 for the columns it defines, as compute() does.
   * \param[in] grid the grid the features were computed on
   * \param[in] features its cell features
   * \param[out] wide features.cells.size() rows × lidar_wide_context_feature_count, fully overwritten
   * \throws InvalidInput as compute()
   */
  void
  computeWide(const TerrainGrid& grid, const LidarCellFeatures& features, FeatureMatrix& wide);

private:
  /** Fills mean_heights_ and mean_intensities_ of the features' cells. */
  void
  cellMeans(const TerrainGrid& grid, const LidarCellFeatures& features, const char* method);

  std::vector<float> mean_heights_;    // per grid cell, NaN when empty
  std::vector<float> mean_intensities_; // per grid cell, NaN when empty
  std::vector<float> ground_heights_, ground_intensities_; // scratch of computeWide()
};

} // namespace pcl_terrain
