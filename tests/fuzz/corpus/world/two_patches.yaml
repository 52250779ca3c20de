# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# A test scene: asphalt for x < 3 m, grass beyond, one box; the robot drives 6 m east along y = 0.
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: asphalt
regions:
  - {class: grass, rectangle: [3, -20, 40, 20]}
obstacles:
  - {type: stone, shape: box, centre: [5, 1.5], size: [0.5, 0.5], height: 0.4}
trajectory:
  speed_mps: 1.0
  waypoints: [[-2, 0], [4, 0]]
