#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The ablation of the LiDAR features and forests beyond the dissertation (issue 16), in one command:
#
#   docs/experiments/lidar_features.sh build/apps/pcl_terrain out/lidar_features
#
# Variants: the dissertation's `lidar` (Eq. 4.4), + context (`lidar_context`), + normalized
# intensity (`lidar_normalized`, `lidar_context_normalized`), + class balancing (--balance),
# + tuning (--tune, an inner cross-validation on the training data only), + the wide window
# (`lidar_context_wide`, alone and with --balance --tune), on
# 1. SemanticKITTI: a model trained on labelled scan 0 tested on scan 1, the other direction
#    (scan 1 → scan 0), and 5-fold CV over 5 m tiles of both scans
#    (../shared/data/semantickitti-00-mini),
# 2. RELLIS-3D frame 000104: 5-fold CV over 5 m tiles (../shared/data/rellis3d-000104),
# 3. the simulated drives of docs/experiments/cellwise_simulated.sh (one lap per lighting setting,
#    same seeds), Tab. 4.1 analogue: 20 cm cells, 5-fold CV over 4 m world tiles,
# and writes OUT/tables.md (also printed). Needs bash and python3 (standard library only).
# DATA (default ../shared/data beside the repository) is where the real data live; a missing data
# set is skipped. Re-running with the same OUT reuses the drives and reports already there.
# SIM_VARIANTS (default: all) limits the simulated runs, e.g. SIM_VARIANTS="lidar lidar_context".
# Run time of a simulated row (2 shared cores): an untuned setting 20-45 s, untuned general 10 min;
# a tuned one (nested: 8 candidates x 3 inner folds in each outer fold) several times that.
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"

DATA=${DATA:-$REPO/../shared/data}
WORLD=$REPO/samples/worlds/campus_loop.yaml
SETTINGS=(morning midday dusk night)
declare -A SEED=([morning]=11 [midday]=12 [dusk]=13 [night]=14)
# name → options (feature set and forest options)
VARIANTS=(lidar lidar_context lidar_normalized lidar_context_normalized balanced tuned wide wide_tuned)
declare -A OPTIONS=([lidar]="-f lidar" [lidar_context]="-f lidar_context" [lidar_normalized]="-f lidar_normalized"
                    [lidar_context_normalized]="-f lidar_context_normalized"
                    [balanced]="-f lidar_context --balance" [tuned]="-f lidar_context --balance --tune"
                    [wide]="-f lidar_context_wide" [wide_tuned]="-f lidar_context_wide --balance --tune")
read -r -a SIM_VARIANTS <<< "${SIM_VARIANTS:-${VARIANTS[*]}}"

mkdir -p "$OUT/drives" "$OUT/reports" "$OUT/logs" "$OUT/models"

# One run: NAME COMMAND ARGS...; skipped if its report exists.
run() {
  local name=$1 command=$2 report=$OUT/reports/$1.json log=$OUT/logs/$1.log
  shift 2
  [[ -s $report ]] && return 0
  echo "$command $name"
  if ! "$TOOL" "$command" "$@" --report "$report.tmp" > "$log" 2>&1; then
    echo "$command $name failed:" >&2
    tail -5 "$log" >&2
    exit 1
  fi
  mv "$report.tmp" "$report"
}

# SemanticKITTI ------------------------------------------------------------------------------
K=$DATA/semantickitti-00-mini/velodyne
if [[ -f $K/000000.bin && -f $K/000001.bin ]]; then
  kitti=(-c "$REPO/samples/config/semantickitti.yaml")
  for v in "${VARIANTS[@]}"; do
    # Scan 1 has no terrain cell (both scans together have 2), so the scan-0 model leaves it out;
    # --tile-size in training gives --tune its groups (5 m tiles of scan 0).
    run "kitti_train_$v" train "$K/000000.bin" "${kitti[@]}" --classes road,sidewalk,parking,vegetation --tile-size 5 \
        ${OPTIONS[$v]} -o "$OUT/models/kitti_$v.forest"
    run "kitti_test_$v" evaluate --model "$OUT/models/kitti_$v.forest" --test "$K/000001.bin" "${kitti[@]}"
    # The other direction: a scan-1 model tested on scan 0.
    run "kitti_train10_$v" train "$K/000001.bin" "${kitti[@]}" --classes road,sidewalk,parking,vegetation --tile-size 5 \
        ${OPTIONS[$v]} -o "$OUT/models/kitti10_$v.forest"
    run "kitti_test10_$v" evaluate --model "$OUT/models/kitti10_$v.forest" --test "$K/000000.bin" "${kitti[@]}"
    run "kitti_cv_$v" evaluate "$K/000000.bin" "$K/000001.bin" "${kitti[@]}" --classes road,sidewalk,parking,terrain,vegetation \
        --tile-size 5 -k 5 ${OPTIONS[$v]}
  done
fi

# RELLIS-3D ----------------------------------------------------------------------------------
R=$DATA/rellis3d-000104/000104.bin
if [[ -f $R ]]; then
  for v in "${VARIANTS[@]}"; do
    run "rellis_cv_$v" evaluate "$R" --labels rellis3d --intensity-scale 100 -c "$REPO/samples/config/rellis3d.yaml" \
        --tile-size 5 -k 5 ${OPTIONS[$v]}
  done
fi

# Simulated drives ---------------------------------------------------------------------------
for s in "${SETTINGS[@]}"; do
  drive=$OUT/drives/$s
  [[ -f $drive/drive.yaml ]] && continue
  echo "simulate $s (seed ${SEED[$s]})"
  "$TOOL" simulate "$WORLD" --setting "$s" --seed "${SEED[$s]}" --speed 3 --image-every 8 -o "$drive" \
      > "$OUT/logs/simulate_$s.log" 2>&1 || { tail -5 "$OUT/logs/simulate_$s.log" >&2; exit 1; }
done
for v in "${SIM_VARIANTS[@]}"; do
  for s in "${SETTINGS[@]}" general; do
    if [[ $s == general ]]; then inp=("${SETTINGS[@]/#/$OUT/drives/}"); else inp=("$OUT/drives/$s"); fi
    run "sim_${v}_$s" evaluate "${inp[@]}" -c "$REPO/samples/config/fx6_dataset2.yaml" --tile-size 4 -k 5 ${OPTIONS[$v]}
  done
done

# Tables -------------------------------------------------------------------------------------
python3 - "$OUT" "${VARIANTS[@]}" << 'PY' | tee "$OUT/tables.md"
import json, os, sys
out, variants = sys.argv[1], sys.argv[2:]
labels = {"lidar": "`lidar` (Eq. 4.4, the dissertation)", "lidar_context": "`lidar_context` (+ context)",
          "lidar_normalized": "`lidar_normalized` (+ normalized intensity)",
          "lidar_context_normalized": "`lidar_context_normalized` (+ both)",
          "balanced": "`lidar_context` + `--balance`", "tuned": "`lidar_context` + `--balance --tune`",
          "wide": "`lidar_context_wide` (+ wide window)", "wide_tuned": "`lidar_context_wide` + `--balance --tune`"}

def load(name):
    path = os.path.join(out, "reports", name + ".json")
    return json.load(open(path)) if os.path.exists(path) else None

def rates(name, min_cells=0):
    """(rate over all classes, rate over classes with >= min_cells test cells, accuracy, per-class)."""
    r = load(name)
    if r is None:
        return None
    counts = [sum(row) for row in r["confusion_matrix"]]
    per = [r["confusion_matrix"][k][k] / counts[k] if counts[k] else None for k in range(len(counts))]
    kept = [p for p, n in zip(per, counts) if n >= max(min_cells, 1)]
    correct = sum(r["confusion_matrix"][k][k] for k in range(len(counts)))
    return (100 * r["classification_rate"], 100 * sum(kept) / len(kept), 100 * correct / sum(counts),
            {c: (None if p is None else 100 * p, n) for c, p, n in zip(r["classes"], per, counts)})

def real_table(title, prefix):
    rows = [(v, rates(prefix + v, 20)) for v in variants]
    rows = [(v, r) for v, r in rows if r]
    if not rows:
        return
    classes = list(rows[0][1][3])
    print("**%s**\n" % title)
    print("| variant | rate % | rate over classes ≥ 20 cells % | accuracy % | " + " | ".join(classes) + " |")
    print("| --- | ---: | ---: | ---: |" + " ---: |" * len(classes))
    for v, (rate, rate20, accuracy, per) in rows:
        cells = ["–" if per[c][0] is None else "%.1f" % per[c][0] for c in classes]
        print("| %s | %.1f | %.1f | %.1f | %s |" % (labels[v], rate, rate20, accuracy, " | ".join(cells)))
    print("\nTest cells per class: " + ", ".join("%s %d" % (c, rows[0][1][3][c][1]) for c in classes) + "\n")

real_table("SemanticKITTI: trained on scan 0, tested on scan 1", "kitti_test_")
real_table("SemanticKITTI: trained on scan 1, tested on scan 0", "kitti_test10_")
real_table("SemanticKITTI: 5-fold CV over 5 m tiles of scans 0 and 1", "kitti_cv_")
real_table("RELLIS-3D 000104: 5-fold CV over 5 m tiles", "rellis_cv_")

settings = ["morning", "midday", "dusk", "night", "general"]
print("**Simulated drives, Tab. 4.1 analogue: 20 cm cells, 5-fold CV over 4 m world tiles, rate %**\n")
print("| variant | " + " | ".join(settings) + " |")
print("| --- |" + " ---: |" * len(settings))
for v in variants:
    cells = [rates("sim_%s_%s" % (v, s)) for s in settings]
    if any(cells):
        print("| %s | %s |" % (labels[v], " | ".join("–" if c is None else "%.1f" % c[0] for c in cells)))
print()
general = [(v, rates("sim_%s_general" % v)) for v in variants]
general = [(v, r) for v, r in general if r]
if general:
    classes = list(general[0][1][3])
    print("Per-class rates of the general model, %:\n")
    print("| variant | " + " | ".join(classes) + " |")
    print("| --- |" + " ---: |" * len(classes))
    for v, r in general:
        print("| %s | %s |" % (labels[v], " | ".join("%.1f" % r[3][c][0] for c in classes)))
    print()
for v in variants:
    for scan, prefix in (("0", "kitti_train_"), ("1", "kitti_train10_")):
        r = load(prefix + v)
        if r and r.get("forest", {}).get("tuned"):
            f = r["forest"]
            print("- KITTI scan-%s model, %s: --tune chose --active-features %d --max-depth %d --min-samples %d." %
                  (scan, labels[v], f["active_features"], f["max_depth"], f["min_samples"]))
PY
