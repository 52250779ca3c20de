# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause

# The core library: every module but rendering. Sources are picked up per module folder so that a
# new file in src/<module>/ needs no edit here.
file(GLOB_RECURSE PCL_TERRAIN_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER PCL_TERRAIN_SOURCES EXCLUDE REGEX "/src/visualization/")
add_library(pcl_terrain ${PCL_TERRAIN_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_label_maps.cpp)
add_library(pcl_terrain::pcl_terrain ALIAS pcl_terrain)
target_compile_features(pcl_terrain PUBLIC cxx_std_17)
target_include_directories(pcl_terrain PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pcl_terrain
  PUBLIC pcl_common pcl_filters pcl_search pcl_kdtree pcl_sample_consensus pcl_segmentation
         Eigen3::Eigen opencv_core
  PRIVATE pcl_io yaml-cpp GDAL::GDAL opencv_imgproc opencv_imgcodecs opencv_ml opencv_calib3d)
pcl_terrain_set_warnings(pcl_terrain)
pcl_terrain_precompile_headers(pcl_terrain LIBRARY)
pcl_terrain_unity_build(pcl_terrain LIBRARY)
# Compiled alone in a unity build: it and world_grids.cpp each define their own `infinity`, and
# both are edited on other branches (a rename can follow once those are merged).
set_source_files_properties(src/simulation/world_ray.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(pcl_terrain PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# The default label maps (dataset class → terrain class) are compiled in, so that
# `--labels semantickitti` works without knowing where the YAML files were installed.
file(GLOB PCL_TERRAIN_LABEL_MAPS CONFIGURE_DEPENDS ${PCL_TERRAIN_SAMPLES_DIR}/config/labels/*.yaml)
set(PCL_TERRAIN_LABEL_MAP_ENTRIES "")
foreach(map_file IN LISTS PCL_TERRAIN_LABEL_MAPS)
  get_filename_component(map_name ${map_file} NAME_WE)
  file(READ ${map_file} map_text)
  string(APPEND PCL_TERRAIN_LABEL_MAP_ENTRIES "    {\"${map_name}\", R\"pcl_terrain_yaml(${map_text})pcl_terrain_yaml\"},\n")
endforeach()
configure_file(src/io/embedded_label_maps.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_label_maps.cpp @ONLY)

install(TARGETS pcl_terrain EXPORT pcl_terrainTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "visualization" EXCLUDE)

if(PCL_TERRAIN_WITH_VISUALIZATION)
  # Rendering lives in its own target so that grid users do not pull in OpenCV's codecs or VTK.
  file(GLOB_RECURSE PCL_TERRAIN_VIS_SOURCES CONFIGURE_DEPENDS src/visualization/*.cpp)
  list(FILTER PCL_TERRAIN_VIS_SOURCES EXCLUDE REGEX "/src/visualization/vtk/")
  add_library(pcl_terrain_visualization ${PCL_TERRAIN_VIS_SOURCES})
  add_library(pcl_terrain::pcl_terrain_visualization ALIAS pcl_terrain_visualization)
  target_link_libraries(pcl_terrain_visualization PUBLIC pcl_terrain opencv_core PRIVATE opencv_imgproc opencv_imgcodecs)
  pcl_terrain_set_warnings(pcl_terrain_visualization)
  pcl_terrain_precompile_headers(pcl_terrain_visualization LIBRARY)
  pcl_terrain_unity_build(pcl_terrain_visualization LIBRARY)
  set_target_properties(pcl_terrain_visualization PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS pcl_terrain_visualization EXPORT pcl_terrainTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/pcl_terrain/visualization DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_terrain)

  # The off-screen VTK scene renderer (src/visualization/vtk/), again a target of its own: the
  # grid images above need no VTK. VTK stays private (no VTK type in its headers).
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources RenderingCore
               RenderingOpenGL2 RenderingFreeType)
  file(GLOB PCL_TERRAIN_VIEWER_SOURCES CONFIGURE_DEPENDS src/visualization/vtk/*.cpp)
  add_library(pcl_terrain_viewer ${PCL_TERRAIN_VIEWER_SOURCES})
  add_library(pcl_terrain::pcl_terrain_viewer ALIAS pcl_terrain_viewer)
  target_link_libraries(pcl_terrain_viewer PUBLIC pcl_terrain_visualization
    PRIVATE opencv_imgproc VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::RenderingCore
            VTK::RenderingOpenGL2 VTK::RenderingFreeType)
  pcl_terrain_set_warnings(pcl_terrain_viewer)
  pcl_terrain_unity_build(pcl_terrain_viewer LIBRARY)
  set_target_properties(pcl_terrain_viewer PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS pcl_terrain_viewer EXPORT pcl_terrainTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
