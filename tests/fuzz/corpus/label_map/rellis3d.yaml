# RELLIS-3D → pcl_terrain classes. Keys are the RELLIS ids (lower 16 bits of a .label value);
# ids not listed (0 void, 7 sky) carry no ground truth.
classes: [grass, concrete, asphalt, dirt, mud, puddle, rubble, obstacle]
labels:
  3: grass
  23: concrete
  10: asphalt
  1: dirt
  33: mud
  31: puddle
  6: puddle         # water
  34: rubble
  4: obstacle       # tree
  5: obstacle       # pole
  8: obstacle       # vehicle
  9: obstacle       # object
  12: obstacle      # building
  15: obstacle      # log
  17: obstacle      # person
  18: obstacle      # fence
  19: obstacle      # bush
  27: obstacle      # barrier
