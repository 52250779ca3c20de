# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Unity builds: compiling a target's sources as one translation unit per batch parses the PCL,
# Eigen, OpenCV and GoogleTest headers they share once per batch instead of once per source
# (docs/performance.md, "Build and test time"). Two switches, because the cost differs:
# - the test and benchmark programs (PCL_TERRAIN_UNITY_TESTS, ON): their sources are a few hundred
#   lines of their own each, and rarely the one being edited;
# - the libraries and the tool (PCL_TERRAIN_UNITY_LIBRARY, OFF, turned ON by the README's test
#   command): the sources edited daily, where a change to one recompiles its whole batch.
include_guard(GLOBAL)

option(PCL_TERRAIN_UNITY_TESTS "Compile the sources of each test and benchmark program in batches (unity build)" ON)
option(PCL_TERRAIN_UNITY_LIBRARY "Compile the sources of the libraries and the tool in batches (unity build)" OFF)
set(PCL_TERRAIN_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity translation unit of a test program")
set(PCL_TERRAIN_UNITY_LIBRARY_BATCH_SIZE 8 CACHE STRING "Sources per unity translation unit of a library or the tool")

# pcl_terrain_unity_build(<target> TEST|LIBRARY)
function(pcl_terrain_unity_build target kind)
  if(kind STREQUAL "TEST")
    set(enabled ${PCL_TERRAIN_UNITY_TESTS})
    set(batch_size ${PCL_TERRAIN_UNITY_BATCH_SIZE})
  elseif(kind STREQUAL "LIBRARY")
    set(enabled ${PCL_TERRAIN_UNITY_LIBRARY})
    set(batch_size ${PCL_TERRAIN_UNITY_LIBRARY_BATCH_SIZE})
  else()
    message(FATAL_ERROR "pcl_terrain_unity_build(${target} ${kind}): expected TEST or LIBRARY")
  endif()
  if(enabled)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch_size})
    # gcc warns when a class defined in an included file derives from one in an anonymous
    # namespace (a TEST_F on a fixture of its source); in a unity source every source is included,
    # yet the unity source is still the one translation unit that sees them. clang has no such
    # warning and refuses the unknown option under -Werror.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
endfunction()
