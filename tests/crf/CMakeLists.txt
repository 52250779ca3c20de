# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_crf SOURCES test_grid_crf.cpp test_inference.cpp test_parameter_search.cpp test_spatial_model.cpp)
