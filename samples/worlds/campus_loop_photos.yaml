# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The campus loop (campus_loop.yaml, of which this is a copy) with real photographs on the ground
# for the camera (issue 16, docs/results-cellwise.md, "A harder simulated camera"): deep-pavements'
# street-surface crops, read at run time from where they are kept (never bundled), mapped per class
# as its README maps them. The LiDAR sees the same world as in campus_loop.yaml. Without the data:
#   pcl_terrain simulate samples/worlds/campus_loop_photos.yaml --ground-photos DIR -o OUT
# with DIR the deep-pavements images/ folder. Format: docs/simulation.md, "Ground photographs".
name: campus_loop_photos
ground_photos:
  root: ../../../shared/data/deep-pavements/images   # ../shared/data/… beside the repository
  metres_per_pixel: 0.004   # a ~10 cm cobblestone spans ~25 px in the crops
  tile_m: 2                 # one photo, turned and shifted, per 2 m x 2 m ground tile and region
  subset: all               # even / odd: disjoint photos for training and test drives
  classes:
    asphalt: [asphalt]
    cobblestones: [cobblestone, sett]
    tiles: [paving_stones, concrete_plates]
    gravel: [gravel, compacted]
    grass: [grass]
# The camera as a real one responds (docs/simulation.md, "Camera response"): auto exposure to 18 %
# grey, sensor noise amplified by the gain, sRGB output.
camera: {response: srgb, auto_exposure: true, target_mean: 0.18}
# The five classes of §4.6 with the default materials (docs/simulation.md, "Materials").
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: grass            # the lawn inside and around the loop
texture_seed: 7
map: {min: [-12, -12], max: [52, 32]}

regions:
  # The driven path, 3 m wide; the west part of the north side crosses the lawn.
  - {class: asphalt, rectangle: [-1.5, -1.5, 15, 1.5]}
  - {class: cobblestones, rectangle: [15, -1.5, 27, 1.5]}
  - {class: gravel, rectangle: [27, -1.5, 41.5, 1.5]}
  - {class: gravel, rectangle: [38.5, 1.5, 41.5, 10]}
  - {class: tiles, rectangle: [38.5, 10, 41.5, 21.5]}
  - {class: tiles, rectangle: [24, 18.5, 38.5, 21.5]}
  - {class: cobblestones, rectangle: [12, 18.5, 24, 21.5]}
  - {class: asphalt, rectangle: [-1.5, 1.5, 1.5, 18.5]}
  # Beside the path: a car park, a gravel bed, a tiled plaza, a cobbled square, a lawn strip.
  - {class: asphalt, rectangle: [4, -9, 22, -1.5]}
  - {class: gravel, polygon: [[30, 4], [36.5, 3.5], [37, 9], [33, 10.5], [29.5, 8]]}
  - {class: tiles, rectangle: [41.5, 12, 47, 24]}
  - {class: cobblestones, polygon: [[14, 21.5], [24, 21.5], [22, 27], [17, 28], [13, 25]]}
  - {class: grass, rectangle: [-1.5, 7, 1.5, 9]}      # a lawn crossing on the asphalt path
  - {class: asphalt, path: [[1.5, 14], [8, 14], [8, 18.5]], width: 1.6}   # a side path to the north lawn
  - {class: tiles, rectangle: [2, 1.5, 26, 3.5]}     # a sidewalk along the south side, behind a kerb

# Ground relief (z = 0 elsewhere): the kerbed sidewalk, and the east part of the campus on a
# plateau 0.35 m up, reached by a 5 % ramp that the loop climbs on its south side and descends on
# its north side (through the covered passage).
elevations:
  - {rectangle: [2, 1.5, 26, 3.5], height: 0.12}                              # kerb, 12 cm
  - {rectangle: [27, -12, 34, 32], height: 0, slope: [0.05, 0], origin: [27, 0]}  # ramp
  - {rectangle: [34, -12, 52, 32], height: 0.35}                              # plateau

obstacles:
  # The covered passage over the tiles of the north side: roof, pillars, a wall on its north.
  - {type: roof, centre: [30, 20], size: [6, 5.2], z_min: 2.4, height: 0.25}
  - {type: pole, centre: [27.2, 17.6], radius: 0.12, height: 2.4}
  - {type: pole, centre: [32.8, 17.6], radius: 0.12, height: 2.4}
  - {type: wall, centre: [30, 22.5], size: [6, 0.25], height: 2.4}
  # A wall west of the asphalt path, benches on the plaza and along the path.
  - {type: wall, centre: [-3.5, 10], size: [14, 0.3], yaw_deg: 90, height: 1.8}
  - {type: bench, centre: [43.5, 15], size: [1.6, 0.5], yaw_deg: 90}
  - {type: bench, centre: [43.5, 19], size: [1.6, 0.5], yaw_deg: 90}
  - {type: bench, centre: [20, 3], size: [1.6, 0.5]}
  # Cars in the car park.
  - {type: car, centre: [8, -5.5], size: [4.2, 1.8], yaw_deg: 90}
  - {type: car, centre: [11.5, -5.5], size: [4.4, 1.8], yaw_deg: 90, colour: [150, 30, 30]}
  - {type: car, centre: [18, -5.5], size: [4.0, 1.7], yaw_deg: 92, colour: [200, 200, 205]}
  # Trees and bushes on the lawn, stones in the gravel bed.
  - {type: tree, centre: [8, 7], radius: 0.18}
  - {type: tree, centre: [20, 10], radius: 0.22, crown_radius: 1.6}
  - {type: tree, centre: [44, 5], radius: 0.2}
  - {type: bush, centre: [4, 4], radius: 0.7}
  - {type: bush, centre: [26, 15], radius: 0.5, height: 0.7}
  - {type: bush, centre: [36, -4], radius: 0.8}
  - {type: stone, centre: [32, 6], radius: 0.35}
  - {type: stone, centre: [35, 8], radius: 0.25, height: 0.3}

trajectory:
  closed: true
  speed_mps: 1.0
  waypoints: [[4, 0], [40, 0], [40, 20], [0, 20], [0, 0]]
