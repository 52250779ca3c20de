#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The camera-descriptor ablation of issue 16 (docs/results-cellwise.md, "Camera descriptors beyond
# the dissertation"), in one command:
#
#   docs/experiments/camera_descriptors.sh build/apps/pcl_terrain out/camera_descriptors
#
# 1. deep-pavements (DATA, default ../shared/data/deep-pavements/images): 5-fold cross-validation
#    over whole images, 10 raw and 6 mapped classes, for every descriptor;
# 2. simulated drives (the four lighting settings of docs/experiments/cellwise_simulated.sh, same
#    world, seeds, speed and camera rate; reused from DRIVES if that holds them): the Tab. 4.4
#    analogue, 5-fold over 4 m world tiles, per setting and "general";
# 3. writes OUT/tables.md (also printed) from the JSON reports.
# Re-running with the same OUT reuses the drives and reports already there. Environment: DATA,
# DRIVES (a folder with morning/ midday/ dusk/ night/ drives), SETS (descriptors, space-separated),
# SIM_SETS (descriptors on the drives, default SETS), SIM_SETTINGS (order of the settings),
# GENERAL (1: also the model of all four drives together; 0 to save time).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"

DATA=${DATA:-$REPO/../shared/data/deep-pavements/images}
DRIVES=${DRIVES:-$OUT/drives}
SETS=${SETS:-lbp ltp colour opponent_lbp lbp_riu2 colour_texture colour_texture_tsurf}
SIM_SETS=${SIM_SETS:-$SETS}
read -r -a SIM_SETTINGS <<< "${SIM_SETTINGS:-morning midday dusk night}"
GENERAL=${GENERAL:-1}
WORLD=$REPO/samples/worlds/campus_loop.yaml
CONFIG=$REPO/samples/config/fx6_dataset2.yaml
SETTINGS=(morning midday dusk night)
declare -A SEED=([morning]=11 [midday]=12 [dusk]=13 [night]=14)
MAP=cobblestone=cobblestones,sett=cobblestones,paving_stones=tiles,concrete_plates=tiles,compacted=gravel,ground=soil
CLASSES=asphalt,cobblestones,tiles,gravel,grass,soil

mkdir -p "$OUT/reports" "$OUT/logs" "$DRIVES"

# One evaluation: NAME ARGUMENTS...; skipped if its report exists.
evaluate() {
  local name=$1 report=$OUT/reports/$1.json log=$OUT/logs/$1.log
  shift
  [[ -s $report ]] && return 0
  echo "evaluate $name"
  if ! "$TOOL" evaluate "$@" --report "$report.tmp" > "$log" 2>&1; then
    echo "evaluate $name failed:" >&2
    tail -5 "$log" >&2
    exit 1
  fi
  mv "$report.tmp" "$report"
}

# deep-pavements, as the Tab. 4.4 analogue on it: folds over whole images.
if [[ -d $DATA ]]; then
  for set in $SETS; do
    evaluate "dp_${set}_raw" "$DATA" -f "$set" -k 5
    evaluate "dp_${set}_mapped" "$DATA" -f "$set" -k 5 --map "$MAP" --classes "$CLASSES"
  done
else
  echo "no deep-pavements at $DATA: its rows stay empty" >&2
fi

# Simulated drives: those SIM_SETTINGS asks for, all four for the general model.
NEEDED=("${SIM_SETTINGS[@]}")
[[ $GENERAL == 1 ]] && NEEDED=("${SETTINGS[@]}")
for s in "${NEEDED[@]}"; do
  [[ -f $DRIVES/$s/drive.yaml ]] && continue
  echo "simulate $s (seed ${SEED[$s]})"
  "$TOOL" simulate "$WORLD" --setting "$s" --seed "${SEED[$s]}" --speed 3 --image-every 8 -o "$DRIVES/$s" \
      > "$OUT/logs/simulate_$s.log" 2>&1
done
for s in "${SIM_SETTINGS[@]}"; do
  for set in $SIM_SETS; do
    evaluate "sim_${set}_$s" "$DRIVES/$s" -c "$CONFIG" --tile-size 4 -k 5 -f "$set"
  done
done
if [[ $GENERAL == 1 ]]; then
  for set in $SIM_SETS; do
    evaluate "sim_${set}_general" "${SETTINGS[@]/#/$DRIVES/}" -c "$CONFIG" --tile-size 4 -k 5 -f "$set"
  done
fi

# Tables -------------------------------------------------------------------------------------
python3 - "$OUT" "$SETS" << 'EOF' | tee "$OUT/tables.md"
import json, os, sys
out, sets = sys.argv[1], sys.argv[2].split()

def rate(name, accuracy=False):
    try:
        with open(os.path.join(out, "reports", name + ".json")) as f:
            r = json.load(f)
    except FileNotFoundError:  # not run
        return "–"
    text = "%.1f" % (100.0 * r["classification_rate"])
    return text + (" (%.1f)" % (100.0 * r["accuracy"]) if accuracy else "")

print("| descriptor | deep-pavements, 10 raw classes: rate % | 6 mapped classes: rate % (accuracy %) |"
      " morning | midday | dusk | night | general |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for s in sets:
    sim = [rate("sim_%s_%s" % (s, t)) for t in ["morning", "midday", "dusk", "night", "general"]]
    print("| %s | %s | %s | %s |" % (s, rate("dp_%s_raw" % s), rate("dp_%s_mapped" % s, True), " | ".join(sim)))
EOF
