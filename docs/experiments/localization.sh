#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Semantic localization (§6.5, §6.7) in one command:
#
#   nice -n 10 docs/experiments/localization.sh build/apps/pcl_terrain out/localization
#
# 1. simulates five LiDAR-only drives of samples/worlds/campus_loop.yaml (seeds 1-5, lighting
#    morning, midday, dusk, night, midday) and a sixth (seed 10) to train the model on, so that no
#    localized drive is the training drive,
# 2. trains the LiDAR forest with its CRF (--spatial) and maps each of the five drives at its
#    odometry (spatio-temporal, §6.3-6.4: the map lives in that drive's odometry frame), and once
#    more at its true poses (to tell the filter's errors from the map's drift),
# 3. §6.7: localizes each drive on the map of each of the other four with each filter seed of
#    SEEDS (2000 particles, κ = 0.5, Alg. 3 with selective resampling, no random particles):
#    20 pairs × 5 seeds = 100 tests (§6.7 counts 80); odometry alone beside it; the 20 pairs once on the maps at
#    the true poses,
# 4. on the five pairs "map i, drive i+1" with each filter seed of SWEEP_SEEDS: κ ∈ {0, 0.25, 0.75,
#    1} (κ = 1 terrain only, κ = 0 elevation only; κ = 0.5 is step 3), 500 and 10 000 particles;
#    with seed 1: a kidnapping at frame KIDNAP_AT, augmented MCL (α_slow = 0.001) and global
#    localization (2000 and 10 000 particles) (the last three with α_slow = 0.001),
# 5. "+ objects" on samples/worlds/campus_loop_objects.yaml (the loop with 16 objects beside the
#    path, the same for every seed): five drives (seeds 1-5) and a sixth (seed 10) for an object
#    forest (train --objects, classes OBJECT_CLASSES), each of the five mapped at its odometry with
#    its object layer (map --spatial --object-model); on the pairs "map i, drive i+1" with each
#    seed of SEEDS: terrain only (κ = 1), terrain + elevation (κ = 0.5), and terrain + elevation +
#    objects (κ = 0.5, --object-model, λ = 0.25), the same drives, maps and seeds for the three,
# 6. writes OUT/tables.md (also printed) from the JSON reports, and OUT/times.tsv.
# Needs bash and python3 (standard library). Results: docs/results-localization.md.
# Environment: SEEDS (default "1 2 3 4 5"), SWEEP_SEEDS (default "1"; "1 2 3 4 5" repeats the
# κ and particle sweeps five times: 120 more localizations), SPEED (3 m/s: 320 frames a loop), RATE (8 Hz),
# TREES (100), KIDNAP_AT (200: about 75 m into the 120 m loop at 3 m/s and 8 Hz).
# Re-running with the same OUT reuses the drives, model, maps and reports already there.
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"
SEEDS=${SEEDS:-"1 2 3 4 5"}
SWEEP_SEEDS=${SWEEP_SEEDS:-1}
SPEED=${SPEED:-3}
RATE=${RATE:-8}
TREES=${TREES:-100}
KIDNAP_AT=${KIDNAP_AT:-200}
OBJECT_CLASSES=${OBJECT_CLASSES:-bench,bush,car,stone,tree}
WORLD=$REPO/samples/worlds/campus_loop.yaml
OBJECT_WORLD=$REPO/samples/worlds/campus_loop_objects.yaml
CONFIG=$REPO/samples/config/fx6_dataset2.yaml
DRIVES=(1 2 3 4 5)
declare -A SETTING=([1]=morning [2]=midday [3]=dusk [4]=night [5]=midday [10]=midday)

mkdir -p "$OUT/reports" "$OUT/logs" "$OUT/runs"
TIMES=$OUT/times.tsv
[[ -f $TIMES ]] || printf 'step\tseconds\n' > "$TIMES"
timed() { # NAME COMMAND…: runs the command, logs its output, appends its wall time
  local name=$1 t0
  shift
  t0=$(date +%s)
  "$@" > "$OUT/logs/$name.log" 2>&1 || { echo "$name failed:" >&2; tail -5 "$OUT/logs/$name.log" >&2; exit 1; }
  printf '%s\t%s\n' "$name" $(($(date +%s) - t0)) >> "$TIMES"
}

for d in "${DRIVES[@]}" 10; do
  [[ -f $OUT/drive_$d/drive.yaml ]] ||
    timed "simulate_$d" "$TOOL" simulate "$WORLD" --seed "$d" --setting "${SETTING[$d]}" --no-camera --speed "$SPEED" \
      --rate "$RATE" -o "$OUT/drive_$d"
done
MODEL=$OUT/campus_crf.forest
[[ -f $MODEL ]] || timed train "$TOOL" train "$OUT/drive_10" --trees "$TREES" --spatial -c "$CONFIG" -o "$MODEL"
for d in "${DRIVES[@]}"; do
  [[ -f $OUT/map_$d/map.yaml ]] || timed "map_$d" "$TOOL" map "$OUT/drive_$d" -m "$MODEL" --spatial -c "$CONFIG" -o "$OUT/map_$d"
  [[ -f $OUT/map_true_$d/map.yaml ]] ||
    timed "map_true_$d" "$TOOL" map "$OUT/drive_$d" -m "$MODEL" --spatial --true-poses -c "$CONFIG" -o "$OUT/map_true_$d"
done

localize() { # NAME MAP DRIVE OPTIONS…: one localization of drive_DRIVE on map_MAP, skipped when its report exists
  local name=$1 map=$2 drive=$3
  shift 3
  [[ -f $OUT/reports/$name.json ]] && return
  echo "localize $name"
  timed "$name" "$TOOL" localize "$OUT/drive_$drive" --map "$OUT/map_$map" -m "$MODEL" --spatial \
    -o "$OUT/runs/$name" --report "$OUT/reports/$name.json" "$@"
}

# Step 5 first: its maps and runs are the newest part of the experiment.
for d in "${DRIVES[@]}" 10; do
  [[ -f $OUT/drive_objects_$d/drive.yaml ]] ||
    timed "simulate_objects_$d" "$TOOL" simulate "$OBJECT_WORLD" --seed "$d" --setting "${SETTING[$d]}" --no-camera \
      --speed "$SPEED" --rate "$RATE" -o "$OUT/drive_objects_$d"
done
OBJECT_MODEL=$OUT/campus_objects.forest
[[ -f $OBJECT_MODEL ]] ||
  timed train_objects "$TOOL" train "$OUT/drive_objects_10" --objects --classes "$OBJECT_CLASSES" --trees "$TREES" \
    -o "$OBJECT_MODEL"
for d in "${DRIVES[@]}"; do
  [[ -f $OUT/map_objects_$d/map.yaml ]] ||
    timed "map_objects_$d" "$TOOL" map "$OUT/drive_objects_$d" -m "$MODEL" --spatial --object-model "$OBJECT_MODEL" \
      -c "$CONFIG" -o "$OUT/map_objects_$d"
done
for m in "${DRIVES[@]}"; do
  l=$((m % 5 + 1))
  for s in $SEEDS; do
    localize "objterrain_m${m}_l${l}_s$s" "objects_$m" "objects_$l" --seed "$s" --kappa 1
    localize "objelevation_m${m}_l${l}_s$s" "objects_$m" "objects_$l" --seed "$s"
    localize "objobjects_m${m}_l${l}_s$s" "objects_$m" "objects_$l" --seed "$s" --object-model "$OBJECT_MODEL"
  done
done

for m in "${DRIVES[@]}"; do
  for l in "${DRIVES[@]}"; do
    [[ $m == "$l" ]] && continue
    for s in $SEEDS; do
      localize "main_m${m}_l${l}_s$s" "$m" "$l" --seed "$s"
    done
  done
done
for m in "${DRIVES[@]}"; do
  for l in "${DRIVES[@]}"; do
    [[ $m == "$l" ]] && continue
    localize "truemap_m${m}_l${l}_s1" "true_$m" "$l" --seed 1
  done
done
for m in "${DRIVES[@]}"; do
  l=$((m % 5 + 1))
  for s in $SWEEP_SEEDS; do
    for k in 0 0.25 0.75 1; do
      localize "kappa${k}_m${m}_l${l}_s$s" "$m" "$l" --seed "$s" --kappa "$k"
    done
    for n in 500 10000; do
      localize "particles${n}_m${m}_l${l}_s$s" "$m" "$l" --seed "$s" --particles "$n"
    done
  done
  localize "kidnap_m${m}_l${l}_s1" "$m" "$l" --seed 1 --kidnap-at "$KIDNAP_AT" --alpha-slow 0.001
  localize "augmented_m${m}_l${l}_s1" "$m" "$l" --seed 1 --alpha-slow 0.001
  for n in 2000 10000; do
    localize "global${n}_m${m}_l${l}_s1" "$m" "$l" --seed 1 --global --particles "$n" --alpha-slow 0.001
  done
done

python3 - "$OUT" <<'EOF' | tee "$OUT/tables.md"
import glob, json, os, statistics, sys

out = sys.argv[1]
reports = {os.path.basename(p)[:-5]: json.load(open(p)) for p in glob.glob(os.path.join(out, "reports", "*.json"))}

def group(prefix):
    return [r for name, r in sorted(reports.items()) if name.startswith(prefix + "_m")]

def mean(values):
    values = [v for v in values if v is not None]
    return statistics.mean(values) if values else float("nan")

def row(label, runs, odometry=False):
    scores = [r["odometry"] if odometry else r for r in runs]
    return "| {} | {}/{} | {:.1f} % | {:.2f} | {:.2f} | {:.2f} | {:.2f} |".format(
        label, sum(s["success"] for s in scores), len(scores), 100 * mean([s["segment_accuracy"] for s in scores]),
        mean([s["mean_position_error_m"] for s in scores]), mean([s["final_position_error_m"] for s in scores]),
        mean([s["max_position_error_m"] for s in scores]), mean([r["mean_filter_ms"] for r in runs]) if not odometry else 0.0)

header = ("| run | successes (§6.7) | frames in the true segment | mean error [m] | final error [m] | worst error [m] | filter [ms/frame] |\n"
          "| --- | --- | --- | --- | --- | --- | --- |")
main = group("main")
print("## §6.7: each drive on the map of each other, filter seeds {}\n".format(sorted({r["seed"] for r in main})))
print(header)
print(row("MCL, 2000 particles, κ = 0.5", main))
pairs = {(r["map"], r["input"]): r for r in main}
print(row("odometry alone (per pair)", list(pairs.values()), odometry=True))
print(row("MCL on maps built at the true poses (no mapping drift), seed 1", group("truemap")))
print()
def seeds(runs):
    return ", ".join(str(s) for s in sorted({r["seed"] for r in runs}))

sweep_seeds = {r["seed"] for r in group("kappa1")}
subset = [r for r in main if int(r["input"][-1]) == int(r["map"][-1]) % 5 + 1 and r["seed"] in sweep_seeds]
print("## κ and particle count: pairs map i, drive i+1, seeds {}\n".format(seeds(subset)))
print(header)
for k in ["0", "0.25", "0.5", "0.75", "1"]:
    runs = subset if k == "0.5" else group("kappa" + k)
    print(row("κ = {}{}".format(k, {"0": " (elevation only)", "1": " (terrain only)"}.get(k, "")), runs))
for n in ["500", "2000", "10000"]:
    runs = subset if n == "2000" else group("particles" + n)
    print(row("{} particles".format(n), runs))
print(row("augmented MCL (α_slow = 0.001), seed 1", group("augmented")))
print()
objects = group("objobjects")
print("## + objects: campus_loop_objects, pairs map i, drive i+1, seeds {}\n".format(seeds(objects)))
print(header)
print(row("terrain only (κ = 1)", group("objterrain")))
print(row("terrain + elevation (κ = 0.5)", group("objelevation")))
print(row("terrain + elevation + objects (κ = 0.5, λ = {})".format(objects[0]["object_share"] if objects else "-"), objects))
print(row("odometry alone (per pair)", list({(r["map"], r["input"]): r for r in objects}.values()), odometry=True))
print()
print("| objects in the localized frames | object cells | frames with object cells | frames |")
print("| --- | --- | --- | --- |")
print("| {:.0f} | {:.0f} | {:.0f} | {:.0f} |  (means per run)".format(mean([r["objects"] for r in objects]),
      mean([r["object_cells"] for r in objects]), mean([r["frames_with_object_cells"] for r in objects]),
      mean([r["frames"] for r in objects])))
print()
print("## Global localization and kidnapping: pairs map i, drive i+1, seed 1, α_slow = 0.001\n")
print("| run | converged / recovered | distance [m] (mean of those that did) | final error [m] |")
print("| --- | --- | --- | --- |")
for n in ["2000", "10000"]:
    runs = group("global" + n)
    done = [r["converged_after_m"] for r in runs if r["converged_after_m"] is not None]
    print("| global, {} particles | {}/{} | {:.1f} | {:.2f} |".format(n, len(done), len(runs), mean(done),
                                                                   mean([r["final_position_error_m"] for r in runs])))
runs = group("kidnap")
done = [r["recovered_after_m"] for r in runs if r["recovered_after_m"] is not None]
print("| kidnapped at frame {} (20 m back) | {}/{} | {:.1f} | {:.2f} |".format(
    runs[0]["kidnap_at"] if runs else "-", len(done), len(runs), mean(done), mean([r["final_position_error_m"] for r in runs])))
print()
print("## The mapping drives' odometry drift (|odometry - truth|)\n")
print("| map | mean [m] | worst [m] | final [m] |")
print("| --- | --- | --- | --- |")
drifts = {r["map"]: r["map_drive_odometry_drift"] for r in main}
for m, d in sorted(drifts.items()):
    print("| {} | {:.2f} | {:.2f} | {:.2f} |".format(os.path.basename(m), d["mean_m"], d["max_m"], d["final_m"]))
EOF
