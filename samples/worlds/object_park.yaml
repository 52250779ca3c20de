# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Object experiments (§6.6, §6.7, Tab. 6.3): a 120 m park path (asphalt, with a gravel and a
# cobbled stretch) past randomly drawn objects of the six classes of the dissertation — bench,
# birch, boxwood, car, roses, stone — drawn from the simulation seed, so that two seeds give two
# different parks. Format: docs/simulation.md, "World files" and "Random objects".
#   pcl_terrain simulate samples/worlds/object_park.yaml --seed 1 --no-camera -o out/park_1
name: object_park
classes: [asphalt, cobblestones, grass, gravel, tiles]
default_class: grass
texture_seed: 3
map: {min: [-5, -12], max: [125, 12]}

regions:
  - {class: asphalt, rectangle: [-2, -1.25, 40, 1.25]}
  - {class: gravel, rectangle: [40, -1.25, 80, 1.25]}
  - {class: cobblestones, rectangle: [80, -1.25, 122, 1.25]}

# Eight objects per class on either side of the path, 1.5–9 m from its centre line.
random_objects:
  - {count_per_class: 8, area: [[3, 2.5], [118, 9]], route_clearance: 1.5, clearance: 0.5}
  - {count_per_class: 8, area: [[3, -9], [118, -2.5]], route_clearance: 1.5, clearance: 0.5}

trajectory:
  speed_mps: 1.0
  waypoints: [[0, 0], [120, 0]]
