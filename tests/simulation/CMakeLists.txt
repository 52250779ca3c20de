# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
pcl_terrain_add_test(test_simulation SOURCES test_synthetic_frame.cpp)
# The world simulator (issue 4): worlds and their reader, LiDAR, robot, drives.
pcl_terrain_add_test(test_world_simulation
  SOURCES test_world.cpp test_lidar_simulator.cpp test_robot.cpp test_drive_simulator.cpp test_random_objects.cpp)
# The grabber's simulated FX6 driving through a world.
if(TARGET pcl_terrain_grabber)
  pcl_terrain_add_test(test_simulated_fx6_world SOURCES test_simulated_fx6_world.cpp LIBS pcl_terrain_grabber)
endif()
# The camera renderer: geometry of the labels, lighting, shadows, a checkerboard OpenCV can find.
# Real photographs on the ground (issue 16): tiny photo folders written by the tests.
pcl_terrain_add_test(test_camera_renderer SOURCES test_camera_renderer.cpp test_ground_photos.cpp test_camera_response.cpp
  LIBS opencv_imgproc opencv_imgcodecs opencv_calib3d)
