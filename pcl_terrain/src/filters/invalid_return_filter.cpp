// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/filters/impl/invalid_return_filter.hpp>

#include <pcl/point_types.h>

template class pcl_terrain::InvalidReturnFilter<pcl::PointXYZ>;
template class pcl_terrain::InvalidReturnFilter<pcl::PointXYZI>;
