// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <pcl_terrain/mapping/terrain_map.h>

#include <vector>

namespace pcl_terrain {

/** \brief The terrain segments of a map: its connected regions of one most probable class
 * (4-neighbourhood), the unit of §6.7's success criterion ("it knows at any time in which exact
 * terrain segment of the track it is located").
 * \details Built once from a map (usually the true terrain map of a simulated drive); cells
 * without terrain data belong to no segment. Segments are numbered in storage order of their
 * first cell. Two regions of the same class that touch only at a corner are two segments.
 * \code
 * const pcl_terrain::TerrainSegments segments(true_map);
 * const bool right = segments.segmentAt(estimate.head<2>()) == segments.segmentAt(truth.head<2>());
 * \endcode
 * \ingroup localization
 */
class TerrainSegments {
public:
  /** \brief Labels the segments of `map` (copying its geometry). */
  explicit TerrainSegments(const TerrainMap& map);

  /** \brief The segment at a map-frame position, or -1 off the map or on a cell without data. */
  int
  segmentAt(const TerrainMap::Position& position) const;

  /** \brief Whether a cell of `segment` lies within `radius_m` of `position` (its nearest point
   * at most that far): "in the right segment" up to a tolerance, so that an estimate a few
   * centimetres across a border is not a failure of §6.7. radius_m = 0 is segmentAt() == segment. */
  bool
  isNear(const TerrainMap::Position& position, int segment, double radius_m) const;

  /** \brief Number of segments. */
  int
  segmentCount() const
  {
    return static_cast<int>(segment_classes_.size());
  }

  /** \brief The terrain class of a segment. */
  int
  segmentClass(int segment) const
  {
    return segment_classes_[static_cast<std::size_t>(segment)];
  }

private:
  TerrainMap::Position origin_;
  double resolution_;
  TerrainMap::Size size_;
  std::vector<int> segment_of_cell_; // -1: no data
  std::vector<int> segment_classes_;
};

} // namespace pcl_terrain
