# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)

# pcl_terrain_add_benchmark(<name> SOURCES <files…> [LIBS <targets…>]): never a ctest test; all of
# them run through the `run_benchmarks` target, which writes JSON next to the binaries.
add_custom_target(run_benchmarks)
function(pcl_terrain_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pcl_terrain ${ARG_LIBS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_definitions(${name} PRIVATE
    PCL_TERRAIN_SAMPLES_DIR="${PCL_TERRAIN_SAMPLES_DIR}"
    PCL_TERRAIN_SHARED_DATA_DIR="${PCL_TERRAIN_SHARED_DATA_DIR}")
  pcl_terrain_set_warnings(${name})
  add_custom_command(TARGET run_benchmarks POST_BUILD
    COMMAND taskset -c 0 $<TARGET_FILE:${name}> --benchmark_format=console
            --benchmark_out=${CMAKE_BINARY_DIR}/benchmarks/${name}.json --benchmark_out_format=json
    COMMENT "Running ${name} on core 0")
  add_dependencies(run_benchmarks ${name})
endfunction()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

file(GLOB PCL_TERRAIN_BENCH_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS PCL_TERRAIN_BENCH_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(dir_name ${dir} NAME)
    add_subdirectory(${dir_name})
  endif()
endforeach()
