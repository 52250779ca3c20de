#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The cell-wise experiments of §4.6 (Tab. 4.1–4.4) on simulated drives, in one command:
#
#   docs/experiments/cellwise_simulated.sh build/apps/pcl_terrain out/cellwise_sim
#
# 1. simulates one lap of samples/worlds/campus_loop.yaml per lighting setting (fixed seeds),
# 2. runs every cross-validation of the four tables with `pcl_terrain evaluate --report`,
# 3. writes OUT/tables.md (also printed) from the JSON reports.
# Needs bash, python3 (standard library only). Results and reading: docs/results-cellwise.md.
#
# Re-running with the same OUT reuses the drives and reports already there (an interrupted run
# resumes); delete OUT to start afresh. Environment overrides for quicker trials (the documented
# figures use the defaults): SPEED (m/s, 3), IMAGE_EVERY (8), FRAMES (empty = the whole lap),
# TILE (m, 4), LIDAR_FOLDS (5), CAMERA_FOLDS (5).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"

WORLD=$REPO/samples/worlds/campus_loop.yaml
SPEED=${SPEED:-3}
IMAGE_EVERY=${IMAGE_EVERY:-8}
FRAMES=${FRAMES:-}
TILE=${TILE:-4}
LIDAR_FOLDS=${LIDAR_FOLDS:-5}
CAMERA_FOLDS=${CAMERA_FOLDS:-5}
SETTINGS=(morning midday dusk night)
declare -A SEED=([morning]=11 [midday]=12 [dusk]=13 [night]=14)
declare -A CONFIG=([20]=$REPO/samples/config/fx6_dataset2.yaml
                   [35]=$REPO/samples/config/fx6_dataset2_cell35.yaml
                   [50]=$REPO/samples/config/fx6_dataset2_cell50.yaml)

mkdir -p "$OUT/drives" "$OUT/reports" "$OUT/logs" "$OUT/confusion"
START=$(date +%s)
TIMES=$OUT/times.tsv
[[ -f $TIMES ]] || printf 'run\tseconds\n' > "$TIMES"

# Drives -------------------------------------------------------------------------------------
for s in "${SETTINGS[@]}"; do
  drive=$OUT/drives/$s
  [[ -f $drive/drive.yaml ]] && continue
  echo "simulate $s (seed ${SEED[$s]})"
  t0=$(date +%s)
  "$TOOL" simulate "$WORLD" --setting "$s" --seed "${SEED[$s]}" --speed "$SPEED" --image-every "$IMAGE_EVERY" \
      ${FRAMES:+--frames "$FRAMES"} -o "$drive" > "$OUT/logs/simulate_$s.log" 2>&1 \
    || { echo "simulate $s failed:" >&2; tail -5 "$OUT/logs/simulate_$s.log" >&2; exit 1; }
  printf 'simulate_%s\t%s\n' "$s" $(($(date +%s) - t0)) >> "$TIMES"
done
ALL_DRIVES=()
for s in "${SETTINGS[@]}"; do ALL_DRIVES+=("$OUT/drives/$s"); done

# One evaluation: NAME INPUT... -- OPTIONS...; skipped if its report exists.
evaluate() {
  local name=$1 report=$OUT/reports/$1.json log=$OUT/logs/$1.log
  shift
  [[ -s $report ]] && return 0
  echo "evaluate $name"
  local t0
  t0=$(date +%s)
  if ! "$TOOL" evaluate "$@" --report "$report.tmp" > "$log" 2>&1; then
    echo "evaluate $name failed:" >&2
    tail -5 "$log" >&2
    exit 1
  fi
  mv "$report.tmp" "$report"
  printf '%s\t%s\n' "$name" $(($(date +%s) - t0)) >> "$TIMES"
}

# Inputs of a setting (or "general": all four drives, the same amount of data from each).
inputs() {
  if [[ $1 == general ]]; then printf '%s\n' "${ALL_DRIVES[@]}"; else echo "$OUT/drives/$1"; fi
}

# Tab. 4.1 (five classes) and Tab. 4.2 (grass vs asphalt): LiDAR, forest of 100 trees, cells of
# 20 / 35 / 50 cm, folds over world tiles (consecutive frames see the same ground).
for size in 20 35 50; do
  for s in "${SETTINGS[@]}" general; do
    mapfile -t inp < <(inputs "$s")
    lidar=(-f lidar -c "${CONFIG[$size]}" --tile-size "$TILE" -k "$LIDAR_FOLDS")
    extra=()
    [[ $size == 20 && $s == general ]] && extra=(-o "$OUT/confusion/lidar_general_20" --title "LiDAR, 20 cm, general model")
    evaluate "t41_${size}_$s" "${inp[@]}" "${lidar[@]}" "${extra[@]}"
    evaluate "t42_${size}_$s" "${inp[@]}" "${lidar[@]}" --classes asphalt,grass
  done
done

# Tab. 4.3: forests of 10 / 200 trees (100: Tab. 4.1) and OpenCV's other classifiers, 20 cm.
for s in "${SETTINGS[@]}" general; do
  mapfile -t inp < <(inputs "$s")
  lidar=(-f lidar -c "${CONFIG[20]}" --tile-size "$TILE" -k "$LIDAR_FOLDS")
  evaluate "t43_rf10_$s" "${inp[@]}" "${lidar[@]}" --trees 10
  evaluate "t43_rf200_$s" "${inp[@]}" "${lidar[@]}" --trees 200
  for c in mlp tree logistic svm; do
    evaluate "t43_${c}_$s" "${inp[@]}" "${lidar[@]}" --classifier "$c"
  done
done

# Tab. 4.4: camera features (LTP k = 9, TSURF σ = 30 as §4.6 found best) over world tiles, and
# LiDAR–LTP fusion (folds over frames: the fusion matches LiDAR and camera cells per grid).
for s in "${SETTINGS[@]}" general; do
  mapfile -t inp < <(inputs "$s")
  camera=(-c "${CONFIG[20]}" --tile-size "$TILE" -k "$CAMERA_FOLDS")
  extra=()
  [[ $s == general ]] && extra=(-o "$OUT/confusion/ltp_general" --title "LTP, general model")
  evaluate "t44_lbp_$s" "${inp[@]}" "${camera[@]}" -f lbp
  evaluate "t44_ltp_$s" "${inp[@]}" "${camera[@]}" -f ltp "${extra[@]}"
  evaluate "t44_tsurf_$s" "${inp[@]}" "${camera[@]}" -f tsurf
  evaluate "t44_tsurfiso_$s" "${inp[@]}" "${camera[@]}" -f tsurf --tsurf-isolated
  evaluate "t44_fusionw_$s" "${inp[@]}" -c "${CONFIG[20]}" -k "$CAMERA_FOLDS" --fusion weighted --fusion-k 0.5
  evaluate "t44_fusionmax_$s" "${inp[@]}" -c "${CONFIG[20]}" -k "$CAMERA_FOLDS" --fusion max
done

printf 'total_this_run\t%s\n' $(($(date +%s) - START)) >> "$TIMES"

# Tables -------------------------------------------------------------------------------------
python3 - "$OUT" "$TILE" "$LIDAR_FOLDS" "$CAMERA_FOLDS" << 'EOF' | tee "$OUT/tables.md"
import json, os, sys
out, tile, lidar_folds, camera_folds = sys.argv[1:5]
settings = ["morning", "midday", "dusk", "night", "general"]
reports = os.path.join(out, "reports")

def load(name):
    path = os.path.join(reports, name + ".json")
    if not os.path.exists(path):  # a run that failed or was not reached: "–" in the tables
        return None
    with open(path) as f:
        return json.load(f)

def rate(name, key=None):
    r = load(name)
    if r is None:
        return "–"
    if key:
        r = r[key]
    return "%.1f" % (100.0 * r["classification_rate"])

def counts(report):
    return {c: sum(row) for c, row in zip(report["classes"], report["confusion_matrix"])}

def table(title, header, rows):
    print("**%s**\n" % title)
    print("| %s | %s |" % (header, " | ".join(settings)))
    print("| --- |" + " ---: |" * len(settings))
    for label, cells in rows:
        print("| %s | %s |" % (label, " | ".join(cells)))
    print()

# Drive sizes.
print("**Drives** (one lap of campus_loop.yaml per setting)\n")
print("| setting | seed | frames | camera images |")
print("| --- | ---: | ---: | ---: |")
for s in settings[:4]:
    drive = os.path.join(out, "drives", s)
    with open(os.path.join(drive, "drive.yaml")) as f:
        info = dict(l.split(":", 1) for l in f if l.count(":") and not l.startswith(" "))
    with open(os.path.join(drive, "frames.csv")) as f:
        header = f.readline().strip().split(",")
        col = header.index("image")
        images = sum(1 for l in f if l.strip().split(",")[col])
    print("| %s | %s | %s | %d |" % (s, info["seed"].strip(), info["frame_count"].strip(), images))
print()
classes = load("t41_20_general")["classes"]
print("**Samples per class** (all four drives; a setting has about a quarter)\n")
print("| samples | %s | total |" % " | ".join(classes))
print("| --- |" + " ---: |" * (len(classes) + 1))
for label, name in [("LiDAR cells, 20 cm", "t41_20_general"), ("LiDAR cells, 35 cm", "t41_35_general"),
                    ("LiDAR cells, 50 cm", "t41_50_general"), ("camera patches, 20 cm", "t44_ltp_general")]:
    if load(name) is None:
        continue
    c = counts(load(name))
    print("| %s | %s | %d |" % (label, " | ".join(str(c.get(k, 0)) for k in classes), sum(c.values())))
print()
for s in settings:
    r = load("t44_fusionw_" + s)
    if r is not None:
        print("- Fusion, %s: %d camera cells, %d of them also classified by the LiDAR." % (s, r["cells"], r["cells_with_lidar"]))
print()

table("Tab. 4.1 analogue: LiDAR, five classes, forest of 100 trees, %s-fold CV over %s m world tiles, rate %%"
      % (lidar_folds, tile), "cell size \\ setting",
      [("%s cm" % z, [rate("t41_%s_%s" % (z, s)) for s in settings]) for z in (20, 35, 50)])
table("Tab. 4.2 analogue: LiDAR, grass vs asphalt, rate %", "cell size \\ setting",
      [("%s cm" % z, [rate("t42_%s_%s" % (z, s)) for s in settings]) for z in (20, 35, 50)])
table("Tab. 4.3 analogue: LiDAR, 20 cm, classifiers, rate %", "classifier \\ setting",
      [("Random forest, 10 trees", [rate("t43_rf10_" + s) for s in settings]),
       ("Random forest, 100 trees", [rate("t41_20_" + s) for s in settings]),
       ("Random forest, 200 trees", [rate("t43_rf200_" + s) for s in settings]),
       ("MLP (OpenCV ANN_MLP)", [rate("t43_mlp_" + s) for s in settings]),
       ("Single tree (OpenCV DTrees; no J48)", [rate("t43_tree_" + s) for s in settings]),
       ("Logistic regression", [rate("t43_logistic_" + s) for s in settings]),
       ("Linear SVM", [rate("t43_svm_" + s) for s in settings])])
table("Tab. 4.4 analogue: camera (20 cm cells, %s-fold CV over %s m world tiles) and fusion (%s-fold CV over frames), rate %%"
      % (camera_folds, tile, camera_folds), "method \\ setting",
      [("LBP", [rate("t44_lbp_" + s) for s in settings]),
       ("LTP, k = 9", [rate("t44_ltp_" + s) for s in settings]),
       ("TSURF, σ = 30", [rate("t44_tsurf_" + s) for s in settings]),
       ("TSURF, σ = 30, isolated patches", [rate("t44_tsurfiso_" + s) for s in settings]),
       ("Fusion with LTP, weighted sum k = 0.5", [rate("t44_fusionw_" + s) for s in settings]),
       ("Fusion with LTP, normalized maximum", [rate("t44_fusionmax_" + s) for s in settings]),
       ("(fusion runs: LTP alone, frame folds)", [rate("t44_fusionw_" + s, "image_only") for s in settings]),
       ("(fusion runs: LiDAR alone, 1/K without a cell)", [rate("t44_fusionw_" + s, "lidar_only") for s in settings])])

print("**Per-class true-positive rates, general models, %**\n")
print("| model | %s |" % " | ".join(classes))
print("| --- |" + " ---: |" * len(classes))
for label, name, key in [("LiDAR 20 cm, forest 100", "t41_20_general", None), ("LTP", "t44_ltp_general", None),
                         ("TSURF", "t44_tsurf_general", None), ("TSURF isolated", "t44_tsurfiso_general", None),
                         ("Fusion, weighted sum", "t44_fusionw_general", "fused")]:
    r = load(name)
    if r is None:
        continue
    if key:
        r = r[key]
    per = r["per_class_rates"]
    get = (lambda k: per[k]) if isinstance(per, dict) else (lambda k: per[classes.index(k)])
    print("| %s | %s |" % (label, " | ".join("%.1f" % (100.0 * get(k)) for k in classes)))
print()
times = [l.rstrip("\n").split("\t") for l in open(os.path.join(out, "times.tsv"))][1:]
total = sum(int(t) for n, t in times if n != "total_this_run")
print("Time of all runs added up: %d s (%.1f min): simulation %d s, evaluations %d s." % (
    total, total / 60.0, sum(int(t) for n, t in times if n.startswith("simulate")),
    sum(int(t) for n, t in times if n.startswith("t4"))))
EOF
