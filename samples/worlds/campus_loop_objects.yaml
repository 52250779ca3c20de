# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The campus loop (campus_loop.yaml, of which this is a copy) with objects along the path, for
# semantic localization with an object layer (§6.6, §6.7; docs/results-localization.md, "+ objects").
# Random objects are drawn from the simulation seed, so drives of two seeds of object_park.yaml pass
# two different parks; here the 16 added objects are fixed, and every drive of every seed passes the
# same ones. They stand 2.5-3.5 m from the path's centre line: the FX6 looks ±25° to the side and
# joins an object's points into one cluster only up to about 6.5 m (object_park.yaml). Their types
# are their object classes: bench, bush, stone, tree, plus the cars of the car park.
name: campus_loop_objects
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
  # Added along the path, counter-clockwise from the start: south, east, north and west sides.
  - {type: stone, centre: [10, -2.6], radius: 0.3, height: 0.5}
  - {type: stone, centre: [24, -2.7], radius: 0.35, height: 0.45}
  - {type: bush, centre: [30, -3], radius: 0.6}
  - {type: bench, centre: [36, 2.8], size: [1.6, 0.5]}
  - {type: bush, centre: [43, 6], radius: 0.5, height: 0.8}
  - {type: tree, centre: [43, 10], radius: 0.2}
  - {type: stone, centre: [37, 13], radius: 0.3, height: 0.5}
  - {type: bench, centre: [43.2, 22], size: [1.6, 0.5]}
  - {type: tree, centre: [22, 16.5], radius: 0.2}
  - {type: bench, centre: [20, 17], size: [1.6, 0.5]}
  - {type: bush, centre: [10, 23], radius: 0.6}
  - {type: stone, centre: [6, 17.2], radius: 0.3, height: 0.5}
  - {type: bench, centre: [3, 16.5], size: [1.6, 0.5], yaw_deg: 90}
  - {type: bush, centre: [3, 11], radius: 0.5}
  - {type: stone, centre: [2.8, 5.5], radius: 0.3, height: 0.5}
  - {type: tree, centre: [-2.5, 2], radius: 0.2}

trajectory:
  closed: true
  speed_mps: 1.0
  waypoints: [[4, 0], [40, 0], [40, 20], [0, 20], [0, 0]]
