# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Another place with the same five classes and the same photographs as campus_loop_photos.yaml:
# a yard of 30 m x 26 m with its own layout (other regions, other sequence along the path, other
# obstacles, another texture seed), for a test drive that shares no place with a training drive on
# the campus loop (issue 16, docs/results-cellwise.md, "A harder simulated camera": place leakage).
# Without the data: pcl_terrain simulate samples/worlds/campus_yard_photos.yaml --ground-photos DIR -o OUT
name: campus_yard_photos
ground_photos:
  root: ../../../shared/data/deep-pavements/images   # ../shared/data/… beside the repository
  metres_per_pixel: 0.004
  tile_m: 2
  subset: all
  classes:
    asphalt: [asphalt]
    cobblestones: [cobblestone, sett]
    tiles: [paving_stones, concrete_plates]
    gravel: [gravel, compacted]
    grass: [grass]
camera: {response: srgb, auto_exposure: true, target_mean: 0.18}
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: asphalt          # the yard is surrounded by asphalt
texture_seed: 23
map: {min: [-8, -8], max: [38, 34]}

regions:
  - {class: grass, rectangle: [1.5, 1.5, 28.5, 24.5]}      # the lawn inside the loop
  # The driven path, 3 m wide, counter-clockwise from the south-west corner.
  - {class: tiles, rectangle: [-1.5, -1.5, 10, 1.5]}
  - {class: gravel, rectangle: [10, -1.5, 22, 1.5]}
  - {class: asphalt, rectangle: [22, -1.5, 31.5, 1.5]}
  - {class: asphalt, rectangle: [28.5, 1.5, 31.5, 12]}
  - {class: cobblestones, rectangle: [28.5, 12, 31.5, 27.5]}
  - {class: cobblestones, rectangle: [18, 24.5, 28.5, 27.5]}
  - {class: grass, rectangle: [6, 24.5, 18, 27.5]}          # a stretch of path over the lawn
  - {class: tiles, rectangle: [-1.5, 24.5, 6, 27.5]}
  - {class: asphalt, rectangle: [-1.5, 12, 1.5, 24.5]}
  - {class: gravel, rectangle: [-1.5, 1.5, 1.5, 12]}
  # Beside the path: a gravel yard, a tiled terrace, a cobbled strip, flower-bed lawn outside.
  - {class: gravel, polygon: [[12, 3], [20, 3], [21, 8], [13, 9]]}
  - {class: tiles, rectangle: [-7, 14, -1.5, 22]}
  - {class: cobblestones, rectangle: [31.5, 4, 35, 20]}
  - {class: grass, polygon: [[8, -1.5], [20, -1.5], [18, -6], [10, -6]]}

obstacles:
  - {type: wall, centre: [15, -7], size: [16, 0.3], height: 2.0}
  - {type: wall, centre: [37, 12], size: [18, 0.3], yaw_deg: 90, height: 1.5}
  - {type: bench, centre: [-4, 16], size: [1.6, 0.5], yaw_deg: 90}
  - {type: bench, centre: [12, 22], size: [1.6, 0.5]}
  - {type: car, centre: [25, -5], size: [4.2, 1.8]}
  - {type: car, centre: [-5, 5], size: [4.4, 1.8], yaw_deg: 90, colour: [40, 60, 150]}
  - {type: tree, centre: [6, 6], radius: 0.2}
  - {type: tree, centre: [24, 18], radius: 0.25, crown_radius: 1.8}
  - {type: tree, centre: [14, 30], radius: 0.2}
  - {type: bush, centre: [20, 14], radius: 0.8}
  - {type: bush, centre: [33.5, 24], radius: 0.6, height: 0.8}
  - {type: stone, centre: [16, 6], radius: 0.3}

trajectory:
  closed: true
  speed_mps: 1.0
  waypoints: [[2, 0], [30, 0], [30, 26], [0, 26], [0, 0]]
