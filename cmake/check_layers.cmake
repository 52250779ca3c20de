# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# Fails when a file of the library includes a module of a higher layer (docs/conventions.md,
# "Layer order"). Run as `cmake -DROOT=<source tree> -P check_layers.cmake`; ROOT holds
# pcl_terrain/{include/pcl_terrain,src}/<module>/ and grabber/{include/pcl_terrain/grabber,src}/.
# An include may point to its own layer or below, never up.
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<source tree>")
endif()

# Layer of every module, bottom (0) to top. The stage modules share layer 0: they take and
# return values and never see files, the pipeline façade, devices or screens.
set(stage_modules common camera filters segmentation grid features classification crf calibration
                  simulation mapping objects localization)
foreach(module IN LISTS stage_modules)
  set(layer_${module} 0)
endforeach()
set(layer_pipeline 1)
set(layer_io 2)
set(layer_training 3)
set(layer_visualization 4)
set(layer_grabber 4)

set(violations "")
file(GLOB_RECURSE library_files
  ${ROOT}/pcl_terrain/include/pcl_terrain/*.h ${ROOT}/pcl_terrain/include/pcl_terrain/*.hpp
  ${ROOT}/pcl_terrain/src/*.h ${ROOT}/pcl_terrain/src/*.cpp ${ROOT}/pcl_terrain/src/*.in
  ${ROOT}/grabber/include/*.h ${ROOT}/grabber/src/*.cpp)
foreach(file IN LISTS library_files)
  if(file MATCHES "/grabber/(include|src)/")
    set(module grabber)
  elseif(file MATCHES "/pcl_terrain/(include/pcl_terrain|src)/([a-z_]+)/")
    set(module ${CMAKE_MATCH_2})
  else()
    continue()
  endif()
  if(NOT DEFINED layer_${module})
    list(APPEND violations "${file}: module '${module}' has no layer, add it to cmake/check_layers.cmake and docs/conventions.md")
    continue()
  endif()
  file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]pcl_terrain/[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX MATCH "pcl_terrain/([a-z_]+)/" _ "${line}")
    set(included ${CMAKE_MATCH_1})
    if(NOT DEFINED layer_${included})
      list(APPEND violations "${file}: includes unknown module '${included}'")
    elseif(layer_${included} GREATER layer_${module})
      list(APPEND violations "${file}: ${module} (layer ${layer_${module}}) includes ${included} (layer ${layer_${included}}), expected only its own layer or below")
    endif()
  endforeach()
endforeach()

if(violations)
  # One plain line per violation (FATAL_ERROR would re-wrap them).
  foreach(violation IN LISTS violations)
    message(NOTICE "${violation}")
  endforeach()
  list(LENGTH violations count)
  message(FATAL_ERROR "layer order violated in ${count} places (docs/conventions.md, \"Layer order\")")
endif()
list(LENGTH library_files checked)
message(STATUS "layer order kept in ${checked} files")
