// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/features/impl/lidar_cell_features.hpp>

#include <pcl/point_types.h>

// Intensity features need an intensity field: PointXYZI only (and PointXYZINormal for users of
// normals).
template class pcl_terrain::LidarFeatureExtractor<pcl::PointXYZI>;
template class pcl_terrain::LidarFeatureExtractor<pcl::PointXYZINormal>;
