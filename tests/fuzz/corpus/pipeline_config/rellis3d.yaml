# pcl_terrain pipeline parameters for RELLIS-3D Ouster OS1-64 scans (off-road).
# Read the scans with `--labels rellis3d --intensity-scale 100` (Ouster intensities are ~0.003).
filter:
  remove_zero_intensity: false
grid:
  x_min: -20
  x_max: 20
  y_min: -20
  y_max: 20
