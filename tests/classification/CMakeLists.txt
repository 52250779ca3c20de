# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_classification SOURCES test_random_forest.cpp test_evaluation.cpp test_baseline_classifiers.cpp test_forest_tuning.cpp LIBS opencv_ml opencv_core)
pcl_terrain_add_test(test_fusion SOURCES test_fusion.cpp)
