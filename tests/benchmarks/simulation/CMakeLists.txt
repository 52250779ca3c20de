# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# Through the shared stage-benchmark helper (pcl_terrain_add_benchmark() cannot attach its run
# command from a subdirectory); the guard keeps a checkout without the helper configurable.
set(PCL_TERRAIN_STAGE_BENCHMARK ${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
if(EXISTS ${PCL_TERRAIN_STAGE_BENCHMARK})
  include(${PCL_TERRAIN_STAGE_BENCHMARK})
  pcl_terrain_add_stage_benchmark(bench_simulation SOURCES bench_simulation.cpp)
endif()
