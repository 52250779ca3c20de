# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_objects
  SOURCES test_euclidean_clusterer.cpp test_upright_box.cpp test_object_features.cpp test_object_samples.cpp test_object_classifier.cpp
  LIBS pcl_segmentation pcl_search pcl_kdtree pcl_io)
