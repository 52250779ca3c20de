# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Precompiled headers: most of a translation unit's compile time here is parsing PCL, Eigen,
# OpenCV and the standard library again. Each kind of target (shared library, test, other
# executable) precompiles them once in a host target; the others of its kind reuse that PCH
# (REUSE_FROM), which is valid because the kinds share their code-generation flags (-fPIC for the
# libraries, none for executables) — a target with other flags would silently parse the headers
# again. ccache caches PCH builds only with the sloppiness set in the top-level CMakeLists.txt.
include_guard(GLOBAL)

# Off by default: measured -26 % CPU per library source on a cold build, but a precompiled header
# defeats ccache (a re-run of CMake rebuilds it and every source then misses), and a warm ccache
# is what the test command and CI rebuild from (docs/performance.md, "Build and test time").
option(PCL_TERRAIN_PRECOMPILED_HEADERS "Precompile the PCL, Eigen, OpenCV and standard headers" OFF)

# Headers nearly every translation unit includes, directly or through pcl_terrain's own headers.
set(PCL_TERRAIN_PCH_HEADERS
  <algorithm> <array> <chrono> <cmath> <cstdint> <cstring> <filesystem> <fstream> <functional>
  <limits> <map> <memory> <optional> <random> <sstream> <string> <utility> <vector>
  <Eigen/Core> <Eigen/Geometry>
  <pcl/point_cloud.h> <pcl/point_types.h> <pcl/common/point_tests.h>
  <opencv2/core.hpp>)

# pcl_terrain_precompile_headers(<target> LIBRARY|TEST|EXECUTABLE)
# Gives <target> the PCH of its kind. The LIBRARY PCH is built by the first library asking (the
# core library, which every other target needs anyway); TEST and EXECUTABLE ones by a host object
# library of one empty source, so that reusing them does not wait for a whole other test to link.
# TEST adds GoogleTest to the headers (every test includes it).
function(pcl_terrain_precompile_headers target kind)
  if(NOT PCL_TERRAIN_PRECOMPILED_HEADERS)
    return()
  endif()
  if(NOT kind MATCHES "^(LIBRARY|TEST|EXECUTABLE)$")
    message(FATAL_ERROR "pcl_terrain_precompile_headers(${target} ${kind}): expected LIBRARY, TEST or EXECUTABLE")
  endif()
  get_property(host GLOBAL PROPERTY PCL_TERRAIN_PCH_HOST_${kind})
  if(NOT host)
    set(headers ${PCL_TERRAIN_PCH_HEADERS})
    if(kind STREQUAL "LIBRARY")
      set(host ${target})
    else()
      string(TOLOWER "pcl_terrain_pch_${kind}" host)
      file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/${host}.cpp CONTENT "// The ${kind} PCH's host: no code of its own.\n")
      add_library(${host} OBJECT ${PROJECT_BINARY_DIR}/${host}.cpp)
      target_link_libraries(${host} PRIVATE pcl_terrain)
      pcl_terrain_set_warnings(${host}) # -Wpedantic changes predefined macros: a PCH without it is refused
      if(kind STREQUAL "TEST")
        target_link_libraries(${host} PRIVATE GTest::gtest)
        list(APPEND headers <gtest/gtest.h>)
      endif()
    endif()
    target_precompile_headers(${host} PRIVATE ${headers})
    set_property(GLOBAL PROPERTY PCL_TERRAIN_PCH_HOST_${kind} ${host})
    if(host STREQUAL target)
      return()
    endif()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${host})
endfunction()
