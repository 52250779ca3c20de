// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/segmentation/impl/ground_plane_tracker.hpp>

#include <pcl/point_types.h>

template class pcl_terrain::GroundPlaneTracker<pcl::PointXYZ>;
template class pcl_terrain::GroundPlaneTracker<pcl::PointXYZI>;
