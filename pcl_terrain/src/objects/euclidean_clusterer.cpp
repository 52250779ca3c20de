// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/objects/impl/euclidean_clusterer.hpp>

#include <pcl/point_types.h>

template class pcl_terrain::EuclideanClusterer<pcl::PointXYZ>;
template class pcl_terrain::EuclideanClusterer<pcl::PointXYZI>;
