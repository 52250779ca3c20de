# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_grabber)
  include(${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
  pcl_terrain_add_stage_benchmark(bench_fx6_decode SOURCES bench_fx6_decode.cpp LIBS pcl_terrain_grabber)
endif()
