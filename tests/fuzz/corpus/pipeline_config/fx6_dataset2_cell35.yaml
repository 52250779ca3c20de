# pcl_terrain pipeline parameters: fx6_dataset2.yaml (an FX6 mounted like data set II, §5.4) with
# grid cells of 35 cm instead of 20 cm, for the cell sizes of Tab. 4.1 and 4.2; nothing else
# differs. 8 m is no multiple of 0.35 m: the grid has ceil(8 / 0.35) = 23 rows and columns and so
# reaches 5 cm further ahead and to the left than the 8 m x 8 m extent. A cell still needs 10 points
# for LiDAR classification (§4.6 keeps that rule for every cell size); a 35 cm cell has 3.1 times
# the area of a 20 cm one, so the rule is met farther from the sensor. Camera patches grow alike
# (the 200 px / 10 px rule is fixed in pixels, not in cells).
ground:
  mounting:
    height: 0.5
    pitch_deg: 25
grid:
  cell_size: 0.35
