# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# pcl_terrain_add_benchmark() cannot be called from a subdirectory (its add_custom_command(TARGET
# run_benchmarks) is refused outside tests/benchmarks/), so the shared stage-benchmark helper is
# used; the guard keeps a checkout without it configurable.
set(PCL_TERRAIN_STAGE_BENCHMARK ${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
if(TARGET pcl_terrain_grabber AND EXISTS ${PCL_TERRAIN_STAGE_BENCHMARK})
  include(${PCL_TERRAIN_STAGE_BENCHMARK})
  pcl_terrain_add_stage_benchmark(bench_fx6_decode SOURCES bench_fx6_decode.cpp LIBS pcl_terrain_grabber)
endif()
