# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# common/: 2-D polygon geometry, the voxel hash.
pcl_terrain_add_test(test_common SOURCES test_polygon.cpp test_voxel_hash.cpp)
