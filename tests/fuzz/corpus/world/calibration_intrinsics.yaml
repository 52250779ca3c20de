# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Camera calibration scene: six 0.5 m checkerboards (8 x 8 squares of 6.25 cm, 7 x 7 inner
# corners, the face toward -x of each board's own frame) beside a straight 7.2 m path, alternately
# left and right, 0.6-0.9 m off it, turned -45 ... 50 degrees and raised by up to 0.2 m. Driving
# past, the camera sees each board at several ranges, from the image centre out to its edges, at
# most two or three at a time and none hiding another: views of many orientations and places, as
# Zhang's method needs. The boards stand upright, so for the LiDAR-camera extrinsic the sensor
# head must be tilted between drives (docs/classification.md, "Calibration").
#   pcl_terrain simulate samples/worlds/calibration_intrinsics.yaml --setting morning --image-every 4 -o out/intrinsics
#   pcl_terrain calibrate out/intrinsics --intrinsics-only -o out/intrinsics_calibration
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: asphalt
regions: []
obstacles:
  - {type: board, centre: [2.0, 0.8], yaw_deg: 35}
  - {type: board, centre: [3.2, -0.7], yaw_deg: -10, z_min: 0.15}
  - {type: board, centre: [4.4, 0.9], yaw_deg: -15}
  - {type: board, centre: [5.6, -0.9], yaw_deg: -45, z_min: 0.0}
  - {type: board, centre: [6.8, 0.6], yaw_deg: 50, z_min: 0.2}
  - {type: board, centre: [8.0, -0.6], yaw_deg: 20}
trajectory:
  speed_mps: 0.4
  waypoints: [[0, 0], [7.2, 0]]
