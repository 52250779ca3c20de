# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Build options for finding memory and undefined-behaviour faults:
#   PCL_TERRAIN_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer on every target (gcc or
#                         clang); the test suite then fails on the first fault it reports.
#   PCL_TERRAIN_FUZZ      additionally builds the libFuzzer targets of tests/fuzz (clang only);
#                         implies the sanitizers and libFuzzer's coverage instrumentation.
# The flags are set for the whole project so that every target, and the precompiled headers they
# share, are built alike.
include_guard(GLOBAL)

option(PCL_TERRAIN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PCL_TERRAIN_FUZZ "Build the libFuzzer targets (clang; implies PCL_TERRAIN_SANITIZE)" OFF)

if(PCL_TERRAIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PCL_TERRAIN_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(PCL_TERRAIN_SANITIZE ON CACHE BOOL "" FORCE)
  # Coverage feedback in every object; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(PCL_TERRAIN_SANITIZE)
  # -fno-sanitize-recover: a UBSan report fails the test instead of scrolling past.
  set(PCL_TERRAIN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${PCL_TERRAIN_SANITIZER_FLAGS})
  add_link_options(${PCL_TERRAIN_SANITIZER_FLAGS})
endif()
