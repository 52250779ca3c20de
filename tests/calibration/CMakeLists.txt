# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_calibration SOURCES test_lidar_camera_extrinsic.cpp)
# Checkerboards, intrinsics and the extrinsic on simulated scenes (calibration_scenes.h).
pcl_terrain_add_test(test_checkerboard_calibration SOURCES test_checkerboard_calibration.cpp)
