# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_mapping SOURCES test_terrain_map.cpp test_cell_projection.cpp test_temporal_fusion.cpp test_elevation_filter.cpp
                     test_map_evaluation.cpp)
