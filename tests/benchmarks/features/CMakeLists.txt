# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
include(${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
pcl_terrain_add_stage_benchmark(bench_lidar_features SOURCES bench_lidar_features.cpp)
