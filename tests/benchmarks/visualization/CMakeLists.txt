# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
if(TARGET pcl_terrain_viewer)
  # PCL's visualizer is the stock side; only this benchmark links it.
  find_package(PCL 1.13 REQUIRED COMPONENTS visualization)
  pcl_terrain_add_stage_benchmark(bench_scene_renderer SOURCES bench_scene_renderer.cpp
                                  LIBS pcl_terrain_viewer pcl_visualization)
endif()
