image: elevation_map.png
resolution_m: 0.050000000000000003
origin_m: [-12, -12]
unit: mm
no_height: 65535
