# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_grid SOURCES test_terrain_grid.cpp test_cell_labels.cpp)
