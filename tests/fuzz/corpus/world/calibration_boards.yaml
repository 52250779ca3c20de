# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Calibration scene: checkerboards (8 x 8 squares of 6.25 cm on 0.5 m boards, the face toward -x
# of each board's own frame) at several distances and angles in front of a robot that starts at
# the origin looking east and inches forward; low enough for the camera pitched 25 degrees down.
# Image-scan pairs for LiDAR-camera calibration:
#   pcl_terrain simulate samples/worlds/calibration_boards.yaml --frames 5 -o out/calibration
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: asphalt
regions: []
obstacles:
  - {type: board, centre: [3.5, -0.2], yaw_deg: 0}
  - {type: board, centre: [4.0, 1.3], yaw_deg: -30, z_min: 0.1}
  - {type: board, centre: [3.6, -1.3], yaw_deg: 35}
  - {type: board, centre: [5.0, 0.7], yaw_deg: 15, z_min: 0.0, reflectance: 0.6}
trajectory:
  speed_mps: 0.2
  waypoints: [[0, 0], [0.2, 0.05], [0.4, 0.0], [0.6, -0.05], [0.8, 0.0]]
