# SemanticKITTI → pcl_terrain classes. Keys are the semantic ids (lower 16 bits of a .label
# value); ids not listed (0 unlabeled, 1 outlier) carry no ground truth.
# Ground classes keep their own names; everything standing above the ground is an obstacle.
classes: [road, sidewalk, parking, terrain, vegetation, obstacle]
labels:
  40: road
  60: road          # lane-marking is painted on the road
  48: sidewalk
  44: parking
  49: terrain       # other-ground
  72: terrain
  70: vegetation
  10: obstacle      # car
  11: obstacle      # bicycle
  13: obstacle      # bus
  15: obstacle      # motorcycle
  16: obstacle      # on-rails
  18: obstacle      # truck
  20: obstacle      # other-vehicle
  30: obstacle      # person
  31: obstacle      # bicyclist
  32: obstacle      # motorcyclist
  50: obstacle      # building
  51: obstacle      # fence
  52: obstacle      # other-structure
  71: obstacle      # trunk
  80: obstacle      # pole
  81: obstacle      # traffic-sign
  99: obstacle      # other-object
  252: obstacle     # moving-car
  253: obstacle     # moving-bicyclist
  254: obstacle     # moving-person
  255: obstacle     # moving-motorcyclist
  256: obstacle     # moving-on-rails
  257: obstacle     # moving-bus
  258: obstacle     # moving-truck
  259: obstacle     # moving-other-vehicle
