# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_tool)
  find_package(nlohmann_json 3 REQUIRED)
  # The commands as a user runs them; live and the bundled-model check render views through the tool's own Xvfb.
  pcl_terrain_add_test(test_apps SOURCES test_grid_command.cpp test_evaluate_spatial.cpp test_map_command.cpp
                       test_live_command.cpp test_bundled_models.cpp test_object_commands.cpp
                       test_simulate_command.cpp test_tool_help.cpp
                       LIBS nlohmann_json::nlohmann_json pcl_io opencv_imgcodecs LABELS display)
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
if(TARGET pcl_terrain_tool)
  # train, evaluate and classify as a user runs them.
  pcl_terrain_add_test(test_classification_tool SOURCES test_classification_tool.cpp
                       LIBS opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
  add_dependencies(test_classification_tool pcl_terrain_tool)
endif()
if(TARGET pcl_terrain_tool AND TARGET pcl_terrain_grabber)
  # record and replay of the FX6 stream through the tool.
  pcl_terrain_add_test(test_fx6_tool SOURCES test_fx6_tool.cpp LIBS pcl_terrain_grabber pcl_io LABELS grabber)
  add_dependencies(test_fx6_tool pcl_terrain_tool)
endif()
