# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

set(PCL_TERRAIN_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Real data sets for development (tests that need them skip when absent)")

if(PCL_TERRAIN_SANITIZE)
  # Not instrumented itself: it only replaces dlclose (see its source for why).
  add_library(pcl_terrain_keep_libraries_mapped SHARED common/keep_libraries_mapped.c)
  target_compile_options(pcl_terrain_keep_libraries_mapped PRIVATE -fno-sanitize=all)
  target_link_options(pcl_terrain_keep_libraries_mapped PRIVATE -fno-sanitize=all)
  set(PCL_TERRAIN_TEST_PRELOAD $<TARGET_FILE:pcl_terrain_keep_libraries_mapped>)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # gcc links ASan's runtime as a library, which must come first among the preloaded ones.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(PCL_TERRAIN_TEST_PRELOAD "${asan_runtime}:${PCL_TERRAIN_TEST_PRELOAD}")
  endif()
  set(PCL_TERRAIN_TEST_ENVIRONMENT ENVIRONMENT "LD_PRELOAD=${PCL_TERRAIN_TEST_PRELOAD}")
endif()

# pcl_terrain_add_test(<name> SOURCES <files…> [LIBS <targets…>] [LABELS <labels…>])
# One GoogleTest executable per module; data paths come in as compile definitions.
function(pcl_terrain_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pcl_terrain ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(PCL_TERRAIN_SANITIZE)
    add_dependencies(${name} pcl_terrain_keep_libraries_mapped)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    PCL_TERRAIN_SAMPLES_DIR="${PCL_TERRAIN_SAMPLES_DIR}"
    PCL_TERRAIN_SHARED_DATA_DIR="${PCL_TERRAIN_SHARED_DATA_DIR}"
    PCL_TERRAIN_TOOL="$<$<TARGET_EXISTS:pcl_terrain_tool>:$<TARGET_FILE:pcl_terrain_tool>>")
  pcl_terrain_set_warnings(${name})
  pcl_terrain_precompile_headers(${name} TEST)
  pcl_terrain_unity_build(${name} TEST)
  # The tests' own code is parsing-bound GoogleTest and fixtures: -O1 compiles it in 28 % less CPU
  # than -O3 (docs/performance.md, "Build and test time"); the library they test keeps -O3.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}" ${PCL_TERRAIN_TEST_ENVIRONMENT})
endfunction()

file(GLOB PCL_TERRAIN_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS PCL_TERRAIN_TEST_DIRS)
  get_filename_component(dir_name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT dir_name STREQUAL "benchmarks")
    add_subdirectory(${dir_name})
  endif()
endforeach()

if(PCL_TERRAIN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
