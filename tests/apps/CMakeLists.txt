# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_tool)
  find_package(nlohmann_json 3 REQUIRED)
  pcl_terrain_add_test(test_apps SOURCES test_grid_command.cpp test_evaluate_spatial.cpp test_map_command.cpp
                       LIBS nlohmann_json::nlohmann_json pcl_io opencv_imgcodecs)
  add_dependencies(test_apps pcl_terrain_tool)
endif()
if(TARGET pcl_terrain_tool)
  # `pcl_terrain calibrate` on drives simulated in the test (tests/calibration/calibration_scenes.h).
  pcl_terrain_add_test(test_calibrate_command SOURCES test_calibrate_command.cpp
                       LIBS nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc)
  add_dependencies(test_calibrate_command pcl_terrain_tool)
endif()
if(TARGET pcl_terrain_tool)
  # `pcl_terrain view` without a display: the tool starts its own Xvfb (or says to use xvfb-run).
  find_package(OpenCV 4 REQUIRED COMPONENTS videoio)
  pcl_terrain_add_test(test_view_command SOURCES test_view_command.cpp
                       LIBS opencv_imgcodecs opencv_videoio LABELS display)
  add_dependencies(test_view_command pcl_terrain_tool)
endif()
if(TARGET pcl_terrain_tool)
  # `pcl_terrain localize` on drives simulated in the test.
  pcl_terrain_add_test(test_localize_command SOURCES test_localize_command.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(test_localize_command pcl_terrain_tool)
endif()
