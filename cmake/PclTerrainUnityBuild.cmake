# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Unity builds of the test and benchmark programs: their sources each parse the same PCL, Eigen,
# OpenCV and GoogleTest headers for a few hundred lines of their own, so compiling a module's test
# sources as one translation unit per batch saves most of that parsing (docs/performance.md,
# "Build and test time"). The library is not built this way: its sources are the ones edited
# daily, and a change to one would recompile its whole batch.
include_guard(GLOBAL)

option(PCL_TERRAIN_UNITY_TESTS "Compile the sources of each test and benchmark program in batches (unity build)" ON)
set(PCL_TERRAIN_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity translation unit of a test program")

# pcl_terrain_unity_build(<target>)
function(pcl_terrain_unity_build target)
  if(PCL_TERRAIN_UNITY_TESTS)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PCL_TERRAIN_UNITY_BATCH_SIZE})
    # gcc warns when a class defined in an included file derives from one in an anonymous
    # namespace (a TEST_F on a fixture of its source); in a unity source every source is included,
    # yet the unity source is still the one translation unit that sees them. clang has no such
    # warning and refuses the unknown option under -Werror.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  endif()
endfunction()
