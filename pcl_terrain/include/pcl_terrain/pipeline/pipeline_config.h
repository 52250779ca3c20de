// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/segmentation/ground_plane_tracker.h>

#include <string>

namespace pcl_terrain {

/** \brief Parameters of the filtering stage (§4.3.1); defaults from §4.6. */
struct FilterStageParameters {
  /** \brief Drop returns with intensity 0 (the FX6's "no measurement"); switch off for sensors
   * that report a legitimate remission of 0, such as KITTI's HDL-64E. */
  bool remove_zero_intensity{true};
  /** \brief Radius outlier removal: neighbourhood radius r, metres (0.15). */
  float radius{0.15f};
  /** \brief Radius outlier removal: neighbours m a point needs within r (3). */
  int min_neighbours{3};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief Parameters of the terrain grid (§4.3, "Terrain grid"); defaults from §4.6. */
struct GridStageParameters {
  /** \brief Extent and cell size (20 cm). */
  GridGeometry geometry;
  /** \brief Cells higher than this hold an obstacle, metres (0.15). */
  float obstacle_height{0.15f};
  /** \brief Minimum points of a classifiable cell (10). */
  int min_points{10};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief Everything the per-frame pipeline needs, as one value read from one YAML file
 * (io::loadPipelineConfig(); keys documented in docs/parameters.md).
 * \details Field names are the YAML keys: `filter.radius`, `ground.candidate_distance`,
 * `grid.cell_size`, … Default-constructed, it holds the dissertation's parameters.
 * \ingroup pipeline
 */
struct PipelineConfig {
  FilterStageParameters filter;
  GroundPlaneTrackerParameters ground;
  GridStageParameters grid;

  /** \brief Throws InvalidParameter naming the first invalid field by its YAML key. */
  void
  validate() const;
};

} // namespace pcl_terrain
