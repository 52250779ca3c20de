# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_tool)
  find_package(nlohmann_json 3 REQUIRED)
  pcl_terrain_add_test(test_apps SOURCES test_grid_command.cpp test_evaluate_spatial.cpp
                       LIBS nlohmann_json::nlohmann_json pcl_io opencv_imgcodecs)
  add_dependencies(test_apps pcl_terrain_tool)
endif()
