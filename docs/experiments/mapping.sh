#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The mapping experiments of §6.7 (Tab. 6.1, Fig. 6.6c/d) in one command:
#
#   docs/experiments/mapping.sh build/apps/pcl_terrain out/mapping [SHARED_DATA_DIR]
#
# 1. simulates laps of samples/worlds/campus_loop.yaml with different seeds and lighting settings
#    (camera images every IMAGE_EVERY frames, so that the lighting shows in the camera runs);
# 2. trains the LiDAR forest + CRF (Eq. 5.2) on the TRAIN drives and an LTP camera forest on
#    CAMERA_TRAIN, one drive per lighting setting (morning, midday, dusk, night), so that no test
#    drive's lighting is unseen;
# 3. maps each TEST drive with `pcl_terrain map --compare` (the four methods of Tab. 6.1 on the
#    same grid cells), LiDAR only at odometry and at the true poses, with the camera, and once
#    more with the centre-point rule instead of Sutherland–Hodgman clipping;
# 4. on SemanticKITTI 00 scans 0–5 (if SHARED_DATA_DIR/semantickitti-00-mini exists): trains on
#    labelled scan 0, maps all six scans and scan 1 alone, both scored on scan 1's labels only;
# 5. writes OUT/tables.md (also printed) from the JSON reports and the figures OUT/fig_6_6c.png,
#    OUT/fig_6_6d_temporal.png, OUT/fig_6_6d_spatio_temporal.png (the same map as 6.6c) and
#    Fig. 6.6d as the dissertation shows it, a grass border cropped out of both maps (REGION):
#    OUT/fig_6_6d_region_temporal.png, OUT/fig_6_6d_region_spatio_temporal.png.
# Needs bash and python3 (standard library only). Results and reading: docs/results-mapping.md.
#
# Re-running with the same OUT reuses what is there (an interrupted run resumes). Environment
# overrides for quicker trials (the documented figures use the defaults): SPEED (m/s, 3),
# IMAGE_EVERY (8), FRAMES (empty = a whole lap), TREES (100).
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 PCL_TERRAIN_TOOL OUTPUT_DIR [SHARED_DATA_DIR]" >&2
  exit 2
fi
TOOL=$(realpath "$1")
OUT=$(realpath -m "$2")
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
DATA=${3:-$REPO/../shared/data}
[[ -x $TOOL ]] || { echo "$0: $TOOL is not an executable" >&2; exit 2; }
command -v python3 > /dev/null || { echo "$0: python3 is needed for the tables" >&2; exit 2; }

WORLD=$REPO/samples/worlds/campus_loop.yaml
CONFIG=$REPO/samples/config/fx6_dataset2.yaml
KITTI_CONFIG=$REPO/samples/config/semantickitti.yaml
SPEED=${SPEED:-3}
IMAGE_EVERY=${IMAGE_EVERY:-8}
FRAMES=${FRAMES:-}
TREES=${TREES:-100}
CLASSES=asphalt,cobblestones,grass,gravel,tiles
TRAIN=(midday_21 morning_22)
CAMERA_TRAIN=(midday_21 morning_22 dusk_26 night_27)
TEST=(dusk_23 night_24 midday_25)
# Fig. 6.6d's window (map frame = world frame at the start, metres): the west side of the loop,
# where the asphalt path (x in [-1.5, 1.5]) crosses a strip of lawn (y in [7, 9]): two grass
# borders across the path, with asphalt north and south of them.
REGION=-2,4,2,12

mkdir -p "$OUT/drives" "$OUT/models" "$OUT/maps" "$OUT/logs"
TIMES=$OUT/times.tsv
[[ -f $TIMES ]] || printf 'run\tseconds\n' > "$TIMES"

# run NAME DONE_FILE COMMAND...: runs once (skipped when DONE_FILE exists), logs and times it.
run() {
  local name=$1 done_file=$2
  shift 2
  [[ -e $done_file ]] && return 0
  echo "$name"
  local t0
  t0=$(date +%s)
  if ! "$@" > "$OUT/logs/$name.log" 2>&1; then
    echo "$name failed:" >&2
    tail -5 "$OUT/logs/$name.log" >&2
    exit 1
  fi
  printf '%s\t%s\n' "$name" $(($(date +%s) - t0)) >> "$TIMES"
}

# Drives: NAME = SETTING_SEED ------------------------------------------------------------------
# CAMERA_TRAIN holds TRAIN.
for drive in "${CAMERA_TRAIN[@]}" "${TEST[@]}"; do
  run "simulate_$drive" "$OUT/drives/$drive/drive.yaml" \
    "$TOOL" simulate "$WORLD" --setting "${drive%_*}" --seed "${drive#*_}" --speed "$SPEED" \
    --image-every "$IMAGE_EVERY" ${FRAMES:+--frames "$FRAMES"} -o "$OUT/drives/$drive"
done
TRAIN_DRIVES=()
for drive in "${TRAIN[@]}"; do TRAIN_DRIVES+=("$OUT/drives/$drive"); done
CAMERA_TRAIN_DRIVES=()
for drive in "${CAMERA_TRAIN[@]}"; do CAMERA_TRAIN_DRIVES+=("$OUT/drives/$drive"); done

# Models ----------------------------------------------------------------------------------------
run train_lidar_crf "$OUT/models/lidar_crf.forest" \
  "$TOOL" train "${TRAIN_DRIVES[@]}" -c "$CONFIG" --classes "$CLASSES" --trees "$TREES" --spatial \
  --tile-cells 40 -o "$OUT/models/lidar_crf.forest"
run train_camera_ltp "$OUT/models/camera_ltp.forest" \
  "$TOOL" train "${CAMERA_TRAIN_DRIVES[@]}" -c "$CONFIG" --classes "$CLASSES" --trees "$TREES" -f ltp \
  -o "$OUT/models/camera_ltp.forest"

# Maps --------------------------------------------------------------------------------------------
CENTRE_CONFIG=$OUT/centre_point.yaml
{ cat "$CONFIG"; printf '\nmap:\n  centre_point: true\n'; } > "$CENTRE_CONFIG"
for drive in "${TEST[@]}"; do
  run "map_lidar_$drive" "$OUT/maps/lidar_$drive/report.json" \
    "$TOOL" map "$OUT/drives/$drive" -m "$OUT/models/lidar_crf.forest" --spatial --compare -c "$CONFIG" \
    --png-every 1000000 --region "$REGION" -o "$OUT/maps/lidar_$drive"
  run "map_truepose_$drive" "$OUT/maps/truepose_$drive/report.json" \
    "$TOOL" map "$OUT/drives/$drive" -m "$OUT/models/lidar_crf.forest" --spatial --compare -c "$CONFIG" --true-poses \
    -o "$OUT/maps/truepose_$drive"
  run "map_camera_$drive" "$OUT/maps/camera_$drive/report.json" \
    "$TOOL" map "$OUT/drives/$drive" -m "$OUT/models/lidar_crf.forest" --camera-model "$OUT/models/camera_ltp.forest" \
    --spatial --compare -c "$CONFIG" -o "$OUT/maps/camera_$drive"
  run "map_centre_$drive" "$OUT/maps/centre_$drive/report.json" \
    "$TOOL" map "$OUT/drives/$drive" -m "$OUT/models/lidar_crf.forest" --spatial --compare -c "$CENTRE_CONFIG" \
    -o "$OUT/maps/centre_$drive"
done
# Fig. 6.6c: the final terrain + elevation map of the first test drive; Fig. 6.6d: its class maps
# fused without and with Eq. 6.7.
FIRST=$OUT/maps/lidar_${TEST[0]}
cp "$FIRST/map.png" "$OUT/fig_6_6c.png"
cp "$FIRST/temporal/map.png" "$OUT/fig_6_6d_temporal.png"
cp "$FIRST/map.png" "$OUT/fig_6_6d_spatio_temporal.png"
cp "$FIRST/temporal/region.png" "$OUT/fig_6_6d_region_temporal.png"
cp "$FIRST/region.png" "$OUT/fig_6_6d_region_spatio_temporal.png"

# SemanticKITTI 00, scans 0–5 ------------------------------------------------------------------
KITTI=$DATA/semantickitti-00-mini
if [[ -d $KITTI/velodyne ]]; then
  run train_kitti "$OUT/models/kitti_crf.forest" \
    "$TOOL" train "$KITTI/velodyne/000000.bin" -c "$KITTI_CONFIG" --classes road,sidewalk,parking,vegetation \
    --trees "$TREES" --spatial --tile-cells 10 -o "$OUT/models/kitti_crf.forest"
  # Sequences of links into the read-only data: the six scans with scan 1's labels only, and
  # scan 1 alone (its pose the first line of its poses.txt).
  for sequence in six single; do
    dir=$OUT/kitti_$sequence
    rm -rf "$dir"
    mkdir -p "$dir/velodyne" "$dir/labels"
    ln -s "$KITTI/calib.txt" "$dir/calib.txt"
    ln -s "$KITTI/labels/000001.label" "$dir/labels/000001.label"
  done
  for i in 0 1 2 3 4 5; do ln -s "$KITTI/velodyne/00000$i.bin" "$OUT/kitti_six/velodyne/00000$i.bin"; done
  head -6 "$KITTI/poses.txt" > "$OUT/kitti_six/poses.txt"
  ln -s "$KITTI/velodyne/000001.bin" "$OUT/kitti_single/velodyne/000001.bin"
  sed -n 2p "$KITTI/poses.txt" > "$OUT/kitti_single/poses.txt"
  for sequence in six single; do
    run "map_kitti_$sequence" "$OUT/maps/kitti_$sequence/report.json" \
      "$TOOL" map "$OUT/kitti_$sequence" -m "$OUT/models/kitti_crf.forest" --spatial --compare -c "$KITTI_CONFIG" \
      --png-every 1 -o "$OUT/maps/kitti_$sequence"
  done
else
  echo "no SemanticKITTI data at $KITTI: its rows are left out"
fi

# Tables ------------------------------------------------------------------------------------------
python3 - "$OUT" "${TEST[@]}" << 'PYEOF' | tee "$OUT/tables.md"
import json, os, sys

out, tests = sys.argv[1], sys.argv[2:]

def report(name):
    path = os.path.join(out, "maps", name, "report.json")
    return json.load(open(path)) if os.path.exists(path) else None

def pct(value):
    return "–" if value is None else f"{100 * value:.1f}"

print("## Tab. 6.1 on simulated test drives (classification rate, %)\n")
print("| drive | sensors | cell-wise | spatial | temporal | spatio-temporal | final map | final temporal map | scored cells |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
for kind, label in (("lidar", "LiDAR"), ("truepose", "LiDAR, true poses"), ("camera", "LiDAR + camera")):
    for drive in tests:
        r = report(f"{kind}_{drive}")
        if r is None:
            continue
        m = r["methods"]
        print(f"| {drive} | {label} | {pct(m['cellwise'])} | {pct(m['spatial'])} | {pct(m['temporal'])} | "
              f"{pct(m['spatio_temporal'])} | {pct(r['classification_rate'])} | {pct(r['temporal_map']['classification_rate'])} | "
              f"{m['scored_cells']} |")
print("| dissertation (Tab. 6.1) | LiDAR + camera | 82.0 | 96.8 | 92.2 | 98.4 | | | |")

METHODS = (("cellwise", "cell-wise"), ("spatial", "spatial"), ("temporal", "temporal"), ("spatio_temporal", "spatio-temporal"))
classes = None
print("\n## Per-class true-positive rates of the four methods (%)\n")
for kind, label in (("lidar", "LiDAR"), ("camera", "LiDAR + camera")):
    for drive in tests:
        r = report(f"{kind}_{drive}")
        if r is None:
            continue
        per_class = r["methods"]["per_class"]
        if classes is None:
            classes = list(per_class["cellwise"])
            print("| drive | sensors | method | " + " | ".join(classes) + " |")
            print("|---|---|---|" + "---:|" * len(classes))
        for method, name in METHODS:
            print(f"| {drive} | {label} | {name} | " + " | ".join(pct(per_class[method][c]) for c in classes) + " |")

print("\n## Fig. 6.6d's window, scored alone (LiDAR, odometry poses; %)\n")
print("| drive | map | window (cells) | scored cells | rate | " + " | ".join(classes or []) + " |")
print("|---|---|---|---:|---:|" + "---:|" * len(classes or []))
for drive in tests:
    r = report(f"lidar_{drive}")
    if r is None or "region" not in r:
        continue
    for key, name in (("map", "spatio-temporal (with Eq. 6.7)"), ("temporal_map", "temporal (without Eq. 6.7)")):
        w = r["region"][key]
        print(f"| {drive} | {name} | {w['size'][0]} x {w['size'][1]} | {w['scored_cells']} | {pct(w['classification_rate'])} | "
              + " | ".join(pct(w["per_class"][c]) for c in classes) + " |")

print("\n## Elevation against the true raster (LiDAR runs)\n")
print("| drive | poses | RMSE (m) | obstacle precision | obstacle recall | cells with a height | true obstacle cells |")
print("|---|---|---:|---:|---:|---:|---:|")
for drive in tests:
    for kind, poses in (("lidar", "odometry"), ("truepose", "true")):
        r = report(f"{kind}_{drive}")
        if r is not None and "elevation_rmse_m" in r:
            print(f"| {drive} | {poses} | {r['elevation_rmse_m']:.3f} | {pct(r['obstacle_precision'])} | "
                  f"{pct(r['obstacle_recall'])} | {r['elevation_cells']} | {r['true_obstacle_cells']} |")

print("\n## Sutherland–Hodgman against the centre-point rule (LiDAR, same drives)\n")
print("| drive | rule | temporal | spatio-temporal | final map | projection + update per frame (ms) |")
print("|---|---|---:|---:|---:|---:|")
for drive in tests:
    for kind, rule in (("lidar", "Sutherland–Hodgman (Eq. 6.1–6.3)"), ("centre", "centre point")):
        r = report(f"{kind}_{drive}")
        if r is not None:
            m = r["methods"]
            print(f"| {drive} | {rule} | {pct(m['temporal'])} | {pct(m['spatio_temporal'])} | {pct(r['classification_rate'])} | "
                  f"{r['mean_map_ms']:.4f} |")

six, single = report("kitti_six"), report("kitti_single")
if six and single:
    print("\n## SemanticKITTI 00 (train on scan 0, score on scan 1's labels)\n")
    print("| map | cell-wise | spatial | temporal | spatio-temporal | final map | scored map cells |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in (("scan 1 alone", single), ("scans 0–5 fused", six)):
        m = r["methods"]
        print(f"| {name} | {pct(m['cellwise'])} | {pct(m['spatial'])} | {pct(m['temporal'])} | {pct(m['spatio_temporal'])} | "
              f"{pct(r['classification_rate'])} | {r['scored_cells']} |")
PYEOF
