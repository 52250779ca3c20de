# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# pcl_io: the tests write binary_compressed PCDs with stock PCL and use its loader as an oracle.
pcl_terrain_add_test(test_io SOURCES test_label_map.cpp test_cloud_reader.cpp test_frame_source.cpp test_grid_output.cpp test_camera_yaml.cpp test_trajectory_reader.cpp
                     test_atomic_file.cpp test_drive.cpp test_map_io.cpp test_mapping_run.cpp test_terrain_raster_map.cpp
                     LIBS pcl_io opencv_core opencv_imgcodecs yaml-cpp)
