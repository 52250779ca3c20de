// SPDX-FileCopyrightText: 2026 pcl_terrain contributors
// SPDX-License-Identifier: BSD-3-Clause
#include <pcl_terrain/grid/impl/terrain_grid_builder.hpp>

#include <pcl/point_types.h>

template class pcl_terrain::TerrainGridBuilder<pcl::PointXYZ>;
template class pcl_terrain::TerrainGridBuilder<pcl::PointXYZI>;
