# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)

# Benchmarks are never ctest tests: each is run (pinned to core 0, JSON next to the binaries)
# by its run_<name> target, and all of them by `run_benchmarks`.
add_custom_target(run_benchmarks)
include(${PROJECT_SOURCE_DIR}/tests/common/stage_benchmark.cmake)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)

file(GLOB PCL_TERRAIN_BENCH_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS PCL_TERRAIN_BENCH_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(dir_name ${dir} NAME)
    add_subdirectory(${dir_name})
  endif()
endforeach()
