image: terrain_map.png
resolution_m: 0.050000000000000003
origin_m: [-12, -12]
classes: [asphalt, cobblestones, grass, gravel, tiles, obstacle]
no_label: 255
