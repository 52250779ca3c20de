format_version: 1
generator: pcl_terrain simulate 0.1.0
classes: [asphalt, cobblestones, grass, gravel, tiles, obstacle]
object_classes: [roof, pole, wall, bench, car, tree, bush, stone]
world: world.yaml
terrain_map: terrain_map.yaml
setting: midday
seed: 1
rate_hz: 8
frame_count: 43
lidar:
  rows: 59
  columns: 29
  min_range_m: 0.1
  max_range_m: 16
  robot_T_lidar:
    translation: [0.3, 0, 0.5]
    rotation_wxyz: [0.976296007, 0, 0.216439614, 0]
camera:
  width: 640
  height: 480
  fx: 500
  fy: 500
  cx: 319.5
  cy: 239.5
  distortion: [-0.12, 0.03, 0, 0, 0]
  camera_T_lidar:
    translation: [0, 0.181261557, 0.0845236523]
    rotation_wxyz: [0.5, 0.5, -0.5, 0.5]
