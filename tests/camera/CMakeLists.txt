# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_camera SOURCES test_camera_model.cpp LIBS opencv_calib3d opencv_core)
