# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

include_guard(GLOBAL)

# pcl_terrain_add_stage_benchmark(<name> SOURCES <files…> [LIBS <targets…>])
# A Google Benchmark program with a run_<name> target that runs it pinned to core 0 and writes
# JSON to <build>/benchmarks/; run_benchmarks (tests/benchmarks/CMakeLists.txt) depends on all of
# them. A target of its own, because CMake refuses add_custom_command(TARGET run_benchmarks)
# outside the directory that created run_benchmarks.
function(pcl_terrain_add_stage_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pcl_terrain ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    PCL_TERRAIN_SAMPLES_DIR="${PCL_TERRAIN_SAMPLES_DIR}"
    PCL_TERRAIN_SHARED_DATA_DIR="${PCL_TERRAIN_SHARED_DATA_DIR}")
  pcl_terrain_set_warnings(${name})
  pcl_terrain_precompile_headers(${name} EXECUTABLE)
  add_custom_target(run_${name}
    COMMAND taskset -c 0 $<TARGET_FILE:${name}> --benchmark_format=console
            --benchmark_out=${CMAKE_BINARY_DIR}/benchmarks/${name}.json --benchmark_out_format=json
    DEPENDS ${name}
    COMMENT "Running ${name} on core 0"
    USES_TERMINAL)
  add_dependencies(run_benchmarks run_${name})
endfunction()
