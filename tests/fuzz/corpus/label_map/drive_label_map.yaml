# Labels of this drive's PCDs: the `label` field is the class index, 255 = none.
classes: [asphalt, cobblestones, grass, gravel, tiles, obstacle]
labels:
  0: asphalt
  1: cobblestones
  2: grass
  3: gravel
  4: tiles
  5: obstacle
