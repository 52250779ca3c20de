# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Fuzz targets of the readers (docs/reliability.md, "Fuzzing and sanitizers"). Each entry point
# is built twice: replay_<name>, with the normal compiler and replay_main.cpp, which the ctest
# test fuzz_corpus.<name> runs over corpus/<name>/ (the seeds and every input that once failed);
# and, with PCL_TERRAIN_FUZZ (clang), the libFuzzer program fuzz_<name>.

# The replay main, compiled once for all the replay programs.
add_library(pcl_terrain_fuzz_replay_main OBJECT replay_main.cpp)
# It links nothing that would carry C++17 to it; clang 14 defaults to C++14 (std::filesystem).
target_compile_features(pcl_terrain_fuzz_replay_main PRIVATE cxx_std_17)
pcl_terrain_set_warnings(pcl_terrain_fuzz_replay_main)

# pcl_terrain_add_fuzz_target(<name> [LIBS <targets…>]): the entry point is fuzz_<name>.cpp.
function(pcl_terrain_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(entry ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  add_executable(replay_${name} ${entry})
  target_link_libraries(replay_${name} PRIVATE pcl_terrain_fuzz_replay_main pcl_terrain ${ARG_LIBS})
  pcl_terrain_set_warnings(replay_${name})
  pcl_terrain_precompile_headers(replay_${name} EXECUTABLE)
  add_test(NAME fuzz_corpus.${name} COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_corpus.${name} PROPERTIES LABELS fuzz TIMEOUT 30)
  if(PCL_TERRAIN_FUZZ)
    add_executable(fuzz_${name} ${entry})
    target_link_libraries(fuzz_${name} PRIVATE pcl_terrain ${ARG_LIBS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    pcl_terrain_set_warnings(fuzz_${name})
    pcl_terrain_precompile_headers(fuzz_${name} EXECUTABLE)
  endif()
endfunction()

pcl_terrain_add_fuzz_target(pcd)
pcl_terrain_add_fuzz_target(kitti)
pcl_terrain_add_fuzz_target(model)
pcl_terrain_add_fuzz_target(pipeline_config)
pcl_terrain_add_fuzz_target(world)
pcl_terrain_add_fuzz_target(label_map)
pcl_terrain_add_fuzz_target(drive)
pcl_terrain_add_fuzz_target(map)
if(TARGET pcl_terrain_grabber)
  pcl_terrain_add_fuzz_target(fx6_stream LIBS pcl_terrain_grabber)
  pcl_terrain_add_fuzz_target(recording_index LIBS pcl_terrain_grabber)
endif()
