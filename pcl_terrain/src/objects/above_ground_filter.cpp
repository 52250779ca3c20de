// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/objects/impl/above_ground_filter.hpp>

#include <pcl/point_types.h>

template class pcl_terrain::AboveGroundFilter<pcl::PointXYZ>;
template class pcl_terrain::AboveGroundFilter<pcl::PointXYZI>;
