// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/grid/terrain_grid.h>
#include <pcl_terrain/mapping/elevation_filter.h>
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

/** \brief Parameters of the terrain map (§6.3); defaults from §4.6 and §6.3. */
struct MapStageParameters {
  /** \brief Side of a map cell, metres (0.2, the grid's cell size, §4.6). */
  float resolution{0.2f};
  /** \brief Most cells the map may grow to (2^26: 2.7 km² at 20 cm). */
  int max_cells{1 << 26};
  /** \brief Lower bound of every map probability (OctoMap-style clamping); 0: none, as §6.3.2. */
  float min_probability{0.0f};
  /** \brief Enter each grid cell only into the map cell under its centre instead of clipping
   * it against every map cell it overlaps (the comparison of §6.3.1; false: Eq. 6.1–6.3). */
  bool centre_point{false};

  /** \brief Throws InvalidParameter naming the first invalid field, as prefix + field name. */
  void
  validate(const std::string& prefix = "") const;
};

/** \brief Everything the per-frame pipeline needs, as one value read from one YAML file
 * (io::loadPipelineConfig(); keys documented in docs/parameters.md).
 * \details Field names are the YAML keys: `filter.radius`, `ground.candidate_distance`,
 * `grid.cell_size`, `map.resolution`, `elevation.reset_height`, … Default-constructed, it holds the dissertation's parameters.
 * \ingroup pipeline
 */
struct PipelineConfig {
  FilterStageParameters filter;
  GroundPlaneTrackerParameters ground;
  GridStageParameters grid;
  MapStageParameters map;
  ElevationFilterParameters elevation;

  /** \brief Throws InvalidParameter naming the first invalid field by its YAML key. */
  void
  validate() const;
};

} // namespace pcl_terrain
