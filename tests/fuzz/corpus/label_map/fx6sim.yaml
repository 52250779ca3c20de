# The classes of the dissertation (§4.6) as written by pcl_terrain's own sample data: the PCD
# field `label` holds the class index directly (0 asphalt … 4 tiles, 5 obstacle).
classes: [asphalt, cobblestones, grass, gravel, tiles, obstacle]
labels:
  0: asphalt
  1: cobblestones
  2: grass
  3: gravel
  4: tiles
  5: obstacle
