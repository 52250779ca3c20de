# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_classification SOURCES test_random_forest.cpp test_evaluation.cpp LIBS opencv_ml opencv_core)
pcl_terrain_add_test(test_fusion SOURCES test_fusion.cpp)
if(TARGET pcl_terrain_tool)
  find_package(nlohmann_json 3 REQUIRED)
  pcl_terrain_add_test(test_classification_tool SOURCES test_classification_tool.cpp
                       LIBS opencv_core opencv_imgcodecs nlohmann_json::nlohmann_json)
  add_dependencies(test_classification_tool pcl_terrain_tool)
endif()
