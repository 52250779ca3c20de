#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Object classification (§6.6, §6.7, Tab. 6.3) in one command:
#
#   docs/experiments/objects.sh build/apps/pcl_terrain out/objects
#
# 1. simulates two parks of samples/worlds/object_park.yaml (seeds 1 and 2: two different sets
#    of objects), LiDAR only,
# 2. cross-validates (10 folds over whole objects) the forests of 10, 100 and 200 trees and the
#    baselines of classification/baseline_classifiers for each number of bins B,
# 3. on SemanticKITTI (when ../shared/data is there): trains on scan 0, tests on scan 1,
# 4. writes OUT/tables.md (also printed) from the JSON reports: per classifier the best B.
# Needs bash and python3 (standard library). Results: docs/results-objects.md.
# Environment: BINS (default "2 4 6 8 10 12 14 16 18 20 22 24 26 28 30"), FOLDS (10).
# Re-running with the same OUT reuses the drives and reports already there.
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"
BINS=${BINS:-"2 4 6 8 10 12 14 16 18 20 22 24 26 28 30"}
FOLDS=${FOLDS:-10}
KITTI=$REPO/../shared/data/semantickitti-00-mini
mkdir -p "$OUT/reports"

for seed in 1 2; do
  [[ -f $OUT/park_$seed/drive.yaml ]] ||
    "$TOOL" simulate "$REPO/samples/worlds/object_park.yaml" --seed $seed --no-camera -o "$OUT/park_$seed"
done

run() { # NAME ARGS…: one evaluation, skipped when its report exists
  local name=$1
  shift
  [[ -f $OUT/reports/$name.json ]] || "$TOOL" evaluate "$@" --report "$OUT/reports/$name.json" > "$OUT/reports/$name.log"
}
for b in $BINS; do
  for trees in 10 100 200; do
    run "sim_forest${trees}_b$b" "$OUT/park_1" "$OUT/park_2" --objects --bins "$b" -k "$FOLDS" --trees "$trees"
  done
  for classifier in mlp logistic svm tree; do
    run "sim_${classifier}_b$b" "$OUT/park_1" "$OUT/park_2" --objects --bins "$b" -k "$FOLDS" --classifier "$classifier"
  done
done

if [[ -f $KITTI/velodyne/000000.bin ]]; then
  for b in $BINS; do
    [[ -f $OUT/kitti_b$b.forest ]] ||
      "$TOOL" train "$KITTI/velodyne/000000.bin" --objects --bins "$b" -c "$REPO/samples/config/semantickitti.yaml" \
        -o "$OUT/kitti_b$b.forest" > /dev/null
    run "kitti_forest100_b$b" --objects --model "$OUT/kitti_b$b.forest" --test "$KITTI/velodyne/000001.bin" \
      -c "$REPO/samples/config/semantickitti.yaml"
  done
fi

python3 - "$OUT" <<'PY'
import glob, json, os, re, sys
out = sys.argv[1]
rows = {}
for path in sorted(glob.glob(os.path.join(out, "reports", "*.json"))):
    name = os.path.basename(path)[:-5]
    data, method, bins = name.split("_")[0], "_".join(name.split("_")[1:-1]), int(name.split("_")[-1][1:])
    report = json.load(open(path))
    rows.setdefault((data, method), []).append((report["classification_rate"], bins, report))
lines = []
for data, title in (("sim", "Simulated parks (seeds 1 and 2), %s-fold cross-validation over whole objects" % os.environ.get("FOLDS", "10")),
                    ("kitti", "SemanticKITTI 00: trained on scan 0, tested on scan 1")):
    keys = [k for k in rows if k[0] == data]
    if not keys:
        continue
    lines += ["", "### " + title, "", "| classifier | best B | classification rate (%) | samples | objects | purity (%) | completeness (%) |",
              "|---|---:|---:|---:|---:|---:|---:|"]
    for key in sorted(keys, key=lambda k: (not k[1].startswith("forest"), int(re.sub(r"\D", "", k[1]) or 0), k[1])):
        rate, bins, report = max(rows[key], key=lambda r: r[0])
        lines.append("| %s | %d | %.1f | %d | %d | %.1f | %.1f |" % (key[1], bins, 100 * rate, report["samples"],
                     report["objects"], 100 * report["purity"], 100 * report["completeness"]))
    lines += ["", "Rate by B (%):", "", "| classifier | " + " | ".join(str(b) for b in sorted({r[1] for k in keys for r in rows[k]})) + " |",
              "|---|" + "---:|" * len({r[1] for k in keys for r in rows[k]})]
    all_bins = sorted({r[1] for k in keys for r in rows[k]})
    for key in sorted(keys):
        by_bin = {r[1]: r[0] for r in rows[key]}
        lines.append("| %s | " % key[1] + " | ".join("%.1f" % (100 * by_bin[b]) if b in by_bin else "–" for b in all_bins) + " |")
text = "\n".join(lines) + "\n"
open(os.path.join(out, "tables.md"), "w").write(text)
print(text)
PY
