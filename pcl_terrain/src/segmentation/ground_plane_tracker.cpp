// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/segmentation/impl/ground_plane_tracker.hpp>

#include <pcl/point_types.h>

namespace pcl_terrain {

void
GroundPlaneTrackerParameters::validate(const std::string& prefix) const
{
  constexpr const char* where = "pcl_terrain::GroundPlaneTrackerParameters";
  check::atLeast(where, prefix + "candidate_distance", candidate_distance, 0.0f);
  check::greater(where, prefix + "msac_distance", msac_distance, 0.0f);
  check::inRange(where, prefix + "max_iterations", max_iterations, 1, max_msac_iterations);
  check::inRange(where, prefix + "min_candidate_fraction", min_candidate_fraction, 0.0f, 1.0f);
  check::atLeast(where, prefix + "max_average_count", max_average_count, 0);
  if (mounting)
    check::greater(where, prefix + "mounting.height", mounting->height_m, 0.0f);
}

} // namespace pcl_terrain

template class pcl_terrain::GroundPlaneTracker<pcl::PointXYZ>;
template class pcl_terrain::GroundPlaneTracker<pcl::PointXYZI>;
