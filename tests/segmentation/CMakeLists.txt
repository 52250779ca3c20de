# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_segmentation
  SOURCES test_ground_plane.cpp test_ground_plane_tracker.cpp
  LIBS pcl_segmentation pcl_sample_consensus)
