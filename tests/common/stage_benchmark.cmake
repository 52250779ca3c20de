# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

include_guard(GLOBAL)

# pcl_terrain_add_stage_benchmark(<name> SOURCES <files…> [LIBS <targets…>])
# Does what tests/benchmarks' pcl_terrain_add_benchmark() means to do, from a subdirectory:
# that function attaches the run command with add_custom_command(TARGET run_benchmarks …), which
# CMake (3.25) refuses outside the directory that created run_benchmarks. Here the run is a
# target of its own, run_<name>, that run_benchmarks depends on; it runs pinned to core 0 and
# writes JSON next to the others.
function(pcl_terrain_add_stage_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pcl_terrain ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    PCL_TERRAIN_SAMPLES_DIR="${PCL_TERRAIN_SAMPLES_DIR}"
    PCL_TERRAIN_SHARED_DATA_DIR="${PCL_TERRAIN_SHARED_DATA_DIR}")
  pcl_terrain_set_warnings(${name})
  add_custom_target(run_${name}
    COMMAND taskset -c 0 $<TARGET_FILE:${name}> --benchmark_format=console
            --benchmark_out=${CMAKE_BINARY_DIR}/benchmarks/${name}.json --benchmark_out_format=json
    DEPENDS ${name}
    COMMENT "Running ${name} on core 0"
    USES_TERMINAL)
  add_dependencies(run_benchmarks run_${name})
endfunction()
