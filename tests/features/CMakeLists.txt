# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_features SOURCES test_lidar_cell_features.cpp test_lidar_context_features.cpp)
pcl_terrain_add_test(test_image_features SOURCES test_image_features.cpp test_feature_sets.cpp test_colour_texture.cpp LIBS opencv_core opencv_imgproc)
pcl_terrain_add_test(test_ground_view SOURCES test_ground_view.cpp LIBS opencv_core opencv_imgproc)
