# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_training SOURCES test_training_data.cpp test_spatial_data.cpp test_object_data.cpp LIBS opencv_core opencv_imgcodecs)
