# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Object experiments (§6.6, §6.7, Tab. 6.3): a 240 m park path (asphalt, then gravel, then
# cobblestones) past randomly drawn objects of the six classes of the dissertation — bench,
# birch, boxwood, car, roses, stone — drawn from the simulation seed, so that two seeds give two
# different parks. Format: docs/simulation.md, "World files" and "Random objects".
#   pcl_terrain simulate samples/worlds/object_park.yaml --seed 1 --no-camera -o out/park_1
#
# Why the objects stand close to the path: the FX6 looks ±25° to the side and its columns are
# 1.7° apart, so an object d metres to the side is in view only from 2.1 d ahead on, and its
# points are 3 cm · range apart; r = 0.2 m joins them into one cluster only up to about 6.5 m.
# Objects 1.2–3.5 m from the centre line are seen whole from about 7 m down to 2.5–7.5 m;
# farther ones only as column strips (docs/objects.md, "The object park").
name: object_park
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: grass
texture_seed: 3
map: {min: [-5, -8], max: [245, 8]}

regions:
  - {class: asphalt, rectangle: [-2, -1.25, 80, 1.25]}
  - {class: gravel, rectangle: [80, -1.25, 160, 1.25]}
  - {class: cobblestones, rectangle: [160, -1.25, 242, 1.25]}

# Per side of the path: three cars (drawn first: they need the most room; their centres at least
# 3.4 m out, since the clearance is taken around the circle about the footprint), five birches, boxwoods and
# roses, eight benches (thin slabs: fewer points each) and ten stones (many too low to rise above
# the 0.15 m candidate height). Two seeds give about 500 or more samples per class (docs/objects.md).
random_objects:
  - {count_per_class: 3, area: [[3, 3.0], [238, 5]], route_clearance: 0.8, clearance: 0.5, classes: [car]}
  - {count_per_class: 3, area: [[3, -5], [238, -3.0]], route_clearance: 0.8, clearance: 0.5, classes: [car]}
  - {count_per_class: 5, area: [[3, 1.2], [238, 3.5]], route_clearance: 0.8, clearance: 0.5,
     classes: [birch, boxwood, roses]}
  - {count_per_class: 5, area: [[3, -3.5], [238, -1.2]], route_clearance: 0.8, clearance: 0.5,
     classes: [birch, boxwood, roses]}
  - {count_per_class: 8, area: [[3, 1.2], [238, 3.5]], route_clearance: 0.8, clearance: 0.5, classes: [bench]}
  - {count_per_class: 8, area: [[3, -3.5], [238, -1.2]], route_clearance: 0.8, clearance: 0.5, classes: [bench]}
  - {count_per_class: 10, area: [[3, 1.2], [238, 3.5]], route_clearance: 0.8, clearance: 0.5, classes: [stone]}
  - {count_per_class: 10, area: [[3, -3.5], [238, -1.2]], route_clearance: 0.8, clearance: 0.5, classes: [stone]}

trajectory:
  speed_mps: 1.0
  waypoints: [[0, 0], [240, 0]]
