# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_filters
  SOURCES test_invalid_return_filter.cpp test_radius_outlier_filter.cpp
  LIBS pcl_filters pcl_search pcl_kdtree)
