# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_grabber)
  pcl_terrain_add_stage_benchmark(bench_fx6_decode SOURCES bench_fx6_decode.cpp LIBS pcl_terrain_grabber)
endif()
