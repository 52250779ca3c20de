# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
include(${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
pcl_terrain_add_stage_benchmark(bench_lidar_features SOURCES bench_lidar_features.cpp)
pcl_terrain_add_stage_benchmark(bench_image_features SOURCES bench_image_features.cpp LIBS opencv_imgproc opencv_core)
pcl_terrain_add_stage_benchmark(bench_ground_view SOURCES bench_ground_view.cpp LIBS opencv_imgproc opencv_core)
