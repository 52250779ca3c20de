# pcl_terrain pipeline parameters for KITTI / SemanticKITTI scans (Velodyne HDL-64E).
# Keys not given keep the dissertation's defaults (docs/parameters.md).
filter:
  remove_zero_intensity: false   # the HDL-64E reports remission 0 on dark surfaces: not invalid
ground:
  mounting:                      # KITTI's recording car: the Velodyne is 1.73 m above the road
    height: 1.73
    pitch_deg: 0
grid:                            # the HDL-64E sees all around: a 40 m × 40 m grid about the car
  x_min: -20
  x_max: 20
  y_min: -20
  y_max: 20
