# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_visualization)
  # Images drawn with OpenCV (no display): grids, panels, localization plots.
  pcl_terrain_add_test(test_grid_image SOURCES test_grid_image.cpp test_localization_image.cpp LIBS pcl_terrain_visualization)
endif()

if(TARGET pcl_terrain_viewer)
  # Renders off-screen; the tests unset DISPLAY, so that each starts (and stops) its own Xvfb.
  pcl_terrain_add_test(test_visualization SOURCES test_headless_display.cpp test_scene_renderer.cpp
                       LIBS pcl_terrain_viewer LABELS display)
endif()
