# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Calibration scene: checkerboards (8 x 8 squares of 10 cm on 0.8 m boards, faces toward -x of
# each board's own frame) at several distances and angles in front of a robot that stands at
# the origin looking east and turns slowly on the spot (trajectory: tiny steps); image-scan pairs
# for LiDAR-camera calibration.
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: asphalt
obstacles:
  - {type: board, centre: [2.5, 0.0], yaw_deg: 0, z_min: 0.2}
  - {type: board, centre: [3.0, 0.9], yaw_deg: -30, z_min: 0.1}
  - {type: board, centre: [3.2, -1.0], yaw_deg: 35, z_min: 0.3}
  - {type: board, centre: [4.0, 0.3], yaw_deg: 15, z_min: 0.0, reflectance: 0.6}
regions: []
trajectory:
  speed_mps: 0.2
  waypoints: [[0, 0], [0.2, 0.05], [0.4, 0.0], [0.6, -0.05], [0.8, 0.0]]
