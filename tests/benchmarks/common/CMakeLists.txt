# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_stage_benchmark(bench_polygon SOURCES bench_polygon.cpp)
