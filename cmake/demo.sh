#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The main job on the embedded default (the README's first command runs it after the build):
#   bash cmake/demo.sh TOOL OUT
# The bundled models (samples/models/, trained by samples/models/train.sh) classify the bundled
# drive with camera fusion and the CRF into the spatio-temporal terrain + elevation map; a second
# drive through the same world is localized on that map; views of the map and of the drive are
# rendered off-screen; `live` runs the simulated FX6 and camera of the same world at 16 Hz through
# the pipeline, localizing on that map; the headline figures are printed at the end.
set -euo pipefail

tool="$1"
out="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
drive=samples/drives/campus_default
config=samples/config/fx6_dataset2.yaml
lidar=samples/models/campus_lidar.forest
camera=samples/models/campus_lbp.forest
rm -rf "$out"
mkdir -p "$out"

# A JSON number by key (the reports are written by the tool; no jq on a fresh machine).
figure() { grep -o "\"$2\": [-0-9.e]*" "$1" | head -1 | sed 's/.*: //'; }

echo "== map: $drive (43 FX6 frames + camera) classified by the LiDAR and LBP forests, fused, CRF (§6.3-6.4)"
"$tool" map "$drive" -m "$lidar" --camera-model "$camera" --spatial -c "$config" -o "$out/map" | tail -1
echo "== localize: another drive through the same world (seed 2, LiDAR only) on that map, Monte Carlo localization (§6.5)"
"$tool" simulate "$drive/world.yaml" --trajectory samples/drives/campus_transition_trajectory.csv --seed 2 --no-camera \
    --frames 43 --rate 8 -o "$out/drive2" | tail -1
"$tool" localize "$out/drive2" --map "$out/map" -m "$lidar" --spatial -o "$out/localization" 2> "$out/localization.log" | tail -1
echo "== views of the map and of the drive, rendered off-screen (VTK)"
"$tool" view "$out/map" --viewpoint top -o "$out/map_top.png" | tail -1
"$tool" view "$drive" -m "$lidar" --camera-model "$camera" --spatial --camera --every 14 -o "$out/views" | tail -1
echo "== live: the simulated FX6 and camera in the drive's world at 16 Hz for 10 s, localized on that map, every 8th frame rendered"
"$tool" live --source "sim:$drive/world.yaml" --rate 16 -m "$lidar" --camera-model "$camera" --spatial -c "$config" \
    --duration 10 --localize-on "$out/map" --map-out "$out/live_map" --view "$out/live_views" --view-every 8 \
    --report "$out/live.json" | tail -4

echo
echo "Outputs in $out/:"
echo "  map/         the terrain + elevation map (GeoTIFF layers, classes.png, elevation.png, obstacles.pgm) and report.json"
echo "  map_top.png  the map rendered from above; views/ the drive's frames coloured by the fused, CRF-refined classes"
echo "  drive2/, localization/  the second drive and its localization on the map (frames.csv, error.png, report.json)"
echo "  live_map/, live_views/, live.json  the live run: its map, its views (with the particles) and its report"
echo "Headline figures:"
echo "  map classification rate (mean per-class true-positive rate against the true terrain): $(figure "$out/map/report.json" classification_rate)"
echo "  localization of the second drive: success $(grep -o '"success": [a-z]*' "$out/localization/report.json" | head -1 | sed 's/.*: //')," \
     "mean position error $(figure "$out/localization/report.json" mean_position_error_m) m," \
     "in the true segment $(figure "$out/localization/report.json" segment_accuracy) of the frames"
echo "  live: $(figure "$out/live.json" received) frames received, $(figure "$out/live.json" processed) processed, $(figure "$out/live.json" dropped) dropped;" \
     "median frame $(grep -A3 '"total"' "$out/live.json" | figure /dev/stdin median) ms;" \
     "$(figure "$out/live.json" localized) frames localized on the map (the world's own path starts 7 m before it)" \
     "with a mean error of $(grep -A4 '"error_m": {' "$out/live.json" | figure /dev/stdin mean) m"
echo "Look at $out/map_top.png and $out/views/; 'build/apps/pcl_terrain --help' lists the commands."
