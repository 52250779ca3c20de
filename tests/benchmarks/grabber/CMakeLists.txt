# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_grabber)
  pcl_terrain_add_stage_benchmark(bench_fx6_decode SOURCES bench_fx6_decode.cpp LIBS pcl_terrain_grabber)
endif()
if(TARGET pcl_terrain_grabber AND TARGET pcl_terrain_viewer)
  # The live worker's budget and a whole LiveSession at 16 Hz with views (docs/performance.md).
  pcl_terrain_add_stage_benchmark(bench_live_session SOURCES bench_live_session.cpp LIBS pcl_terrain_grabber pcl_terrain_viewer)
endif()
