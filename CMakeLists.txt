# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# C is required: Debian VTK 9.1 (pulled in by PCL's io and visualization) needs MPI's C interface.
project(pcl_terrain VERSION 0.1.0 LANGUAGES C CXX)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(PCL_TERRAIN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PCL_TERRAIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PCL_TERRAIN_BUILD_APPS "Build the pcl_terrain command-line tool" ON)
option(PCL_TERRAIN_WITH_VISUALIZATION "Build pcl_terrain_visualization (images of grids and maps)" ON)
option(PCL_TERRAIN_WITH_LIBUSB "Build the FX6 libusb-1.0 transport" ON)
option(PCL_TERRAIN_WERROR "Treat compiler warnings as errors (CI)" OFF)

if(NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(PCL_TERRAIN_CCACHE ccache)
  if(PCL_TERRAIN_CCACHE)
    # Without this sloppiness ccache recompiles every source that uses a precompiled header: the
    # PCH is always newer than the compile's start in a fresh build directory.
    set(PCL_TERRAIN_CCACHE_LAUNCHER ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${PCL_TERRAIN_CCACHE})
    set(CMAKE_C_COMPILER_LAUNCHER ${PCL_TERRAIN_CCACHE_LAUNCHER})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${PCL_TERRAIN_CCACHE_LAUNCHER})
  endif()
endif()

# gold (binutils, so always there with g++) links a test program in 40 % of ld.bfd's CPU time, and
# a full build links some sixty programs (docs/performance.md, "Build and test time").
option(PCL_TERRAIN_LINK_WITH_GOLD "Link with gold instead of the default ld.bfd" ON)
if(PCL_TERRAIN_LINK_WITH_GOLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=gold PCL_TERRAIN_HAVE_GOLD)
  if(PCL_TERRAIN_HAVE_GOLD)
    add_link_options(-fuse-ld=gold)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(PclTerrainWarnings)
include(PclTerrainPrecompiledHeaders)
include(PclTerrainUnityBuild)
include(PclTerrainSanitizers)

set(PCL_TERRAIN_PCL_COMPONENTS common io filters search kdtree sample_consensus segmentation)
find_package(MPI QUIET COMPONENTS C) # before VTK (through PCL): Debian's VTK config expects it
find_package(PCL 1.13 REQUIRED COMPONENTS ${PCL_TERRAIN_PCL_COMPONENTS})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GDAL CONFIG REQUIRED) # map layers as GeoTIFF (io/map_io.cpp)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml calib3d)
find_package(Threads REQUIRED)

set(PCL_TERRAIN_SAMPLES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/samples")

add_subdirectory(pcl_terrain)
add_subdirectory(grabber)
if(PCL_TERRAIN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(PCL_TERRAIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY samples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_terrain/samples)

set(PCL_TERRAIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_terrain)
install(EXPORT pcl_terrainTargets NAMESPACE pcl_terrain:: DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
configure_package_config_file(cmake/pcl_terrainConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_terrainConfig.cmake
  INSTALL_DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_terrainConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcl_terrainConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/pcl_terrainConfigVersion.cmake
        DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
