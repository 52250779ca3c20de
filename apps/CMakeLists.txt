# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS videoio) # `view --video`

# One executable, `pcl_terrain`, git-style: each subcommand is a source file in pcl_terrain/ that
# registers itself, so adding a command touches no other file.
file(GLOB PCL_TERRAIN_TOOL_SOURCES CONFIGURE_DEPENDS pcl_terrain/*.cpp)
add_executable(pcl_terrain_tool ${PCL_TERRAIN_TOOL_SOURCES})
set_target_properties(pcl_terrain_tool PROPERTIES OUTPUT_NAME pcl_terrain)
target_link_libraries(pcl_terrain_tool PRIVATE pcl_terrain pcl_terrain_visualization pcl_terrain_viewer pcl_io
                      opencv_videoio CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET pcl_terrain_grabber)
  target_link_libraries(pcl_terrain_tool PRIVATE pcl_terrain_grabber)
endif()
target_compile_definitions(pcl_terrain_tool PRIVATE
  PCL_TERRAIN_VERSION="${PROJECT_VERSION}"
  PCL_TERRAIN_INSTALLED_SAMPLES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/pcl_terrain/samples")
pcl_terrain_set_warnings(pcl_terrain_tool)
pcl_terrain_precompile_headers(pcl_terrain_tool EXECUTABLE)
pcl_terrain_unity_build(pcl_terrain_tool LIBRARY)
install(TARGETS pcl_terrain_tool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
