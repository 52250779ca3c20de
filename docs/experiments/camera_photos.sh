#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# The Tab. 4.4 analogue on both kinds of simulated drive (issue 16, docs/results-cellwise.md,
# "A harder simulated camera: real photographs on the ground"), in one command:
#
#   docs/experiments/camera_photos.sh build/apps/pcl_terrain out/camera_photos
#
# Per lighting setting (the seeds of cellwise_simulated.sh):
# 1. simulates one lap of campus_loop.yaml (procedural ground) and two of campus_loop_photos.yaml
#    (deep-pavements photographs on the ground, the camera response of its `camera` block): one
#    drawing only the photos of even index in each class folder, one (another seed) only those of
#    odd index, so that no photo is in both; and one lap of campus_yard_photos.yaml (another
#    place, odd photos, seed + 200);
# 2. per descriptor: 5-fold cross-validation over 4 m world tiles on the procedural drive and on the
#    even-photo drive (a photo recurs across folds there), and a model trained on the even-photo
#    drive tested on the odd-photo drive (no photo seen in training) and on the yard drive (neither
#    photo nor place seen in training); the procedural pair of drives (seed, seed + 100) likewise;
# 3. writes OUT/tables.md (also printed) from the JSON reports.
# Environment: PHOTOS (deep-pavements images/, default ../shared/data/deep-pavements/images beside
# the repository), SETS (default "ltp colour_texture lbp tsurf"), SIM_SETTINGS (default
# "morning midday dusk night"), SPEED (3), IMAGE_EVERY (8), PROCEDURAL (1; 0 skips the procedural
# drives, which the photographic worlds' camera block does not change). Re-running with the same OUT reuses
# the drives and reports already there. Needs bash and python3 (standard library only).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"

PHOTOS=${PHOTOS:-$REPO/../shared/data/deep-pavements/images}
SETS=${SETS:-ltp colour_texture lbp tsurf}
read -r -a SIM_SETTINGS <<< "${SIM_SETTINGS:-morning midday dusk night}"
SPEED=${SPEED:-3}
IMAGE_EVERY=${IMAGE_EVERY:-8}
PROCEDURAL=${PROCEDURAL:-1}
CONFIG=$REPO/samples/config/fx6_dataset2.yaml
declare -A SEED=([morning]=11 [midday]=12 [dusk]=13 [night]=14)
[[ -d $PHOTOS ]] || { echo "$0: no photographs at $PHOTOS; set PHOTOS to deep-pavements' images/ folder" >&2; exit 2; }

mkdir -p "$OUT/drives" "$OUT/reports" "$OUT/models" "$OUT/logs"

# One run of the tool: NAME OUTPUT COMMAND...; skipped if OUTPUT exists.
run() {
  local name=$1 output=$2
  shift 2
  [[ -e $output ]] && return 0
  echo "$name"
  if ! nice -n 10 "$TOOL" "$@" > "$OUT/logs/$name.log" 2>&1; then
    echo "$name failed:" >&2
    tail -5 "$OUT/logs/$name.log" >&2
    exit 1
  fi
}

simulate() { # NAME SETTING SEED WORLD [OPTIONS...]
  local name=$1 setting=$2 seed=$3 world=$4
  shift 4
  run "simulate_$name" "$OUT/drives/$name/drive.yaml" simulate "$world" --setting "$setting" --seed "$seed" \
    --speed "$SPEED" --image-every "$IMAGE_EVERY" -o "$OUT/drives/$name" "$@"
}

for s in "${SIM_SETTINGS[@]}"; do
  seed=${SEED[$s]}
  if [[ $PROCEDURAL == 1 ]]; then
    simulate "procedural_$s" "$s" "$seed" "$REPO/samples/worlds/campus_loop.yaml"
    simulate "procedural_test_$s" "$s" $((seed + 100)) "$REPO/samples/worlds/campus_loop.yaml"
  fi
  photos=(--ground-photos "$PHOTOS")
  simulate "photos_even_$s" "$s" "$seed" "$REPO/samples/worlds/campus_loop_photos.yaml" "${photos[@]}" --ground-photos-subset even
  simulate "photos_odd_$s" "$s" $((seed + 100)) "$REPO/samples/worlds/campus_loop_photos.yaml" "${photos[@]}" --ground-photos-subset odd
  simulate "yard_odd_$s" "$s" $((seed + 200)) "$REPO/samples/worlds/campus_yard_photos.yaml" "${photos[@]}" --ground-photos-subset odd
  for set in $SETS; do
    kinds=(photos_even)
    pairs=("photos_even photos_odd" "photos_even yard_odd")
    if [[ $PROCEDURAL == 1 ]]; then
      kinds+=(procedural)
      pairs+=("procedural procedural_test")
    fi
    for kind in "${kinds[@]}"; do
      run "cv_${kind}_${set}_$s" "$OUT/reports/cv_${kind}_${set}_$s.json" evaluate "$OUT/drives/${kind}_$s" -f "$set" \
        -c "$CONFIG" --tile-size 4 -k 5 --report "$OUT/reports/cv_${kind}_${set}_$s.json"
    done
    for pair in "${pairs[@]}"; do
      read -r train test <<< "$pair"
      run "train_${train}_${set}_$s" "$OUT/models/${train}_${set}_$s.forest" train "$OUT/drives/${train}_$s" -f "$set" \
        -c "$CONFIG" -o "$OUT/models/${train}_${set}_$s.forest"
      run "test_${test}_${set}_$s" "$OUT/reports/test_${test}_${set}_$s.json" evaluate --model \
        "$OUT/models/${train}_${set}_$s.forest" --test "$OUT/drives/${test}_$s" -c "$CONFIG" \
        --report "$OUT/reports/test_${test}_${set}_$s.json"
    done
  done
done

python3 - "$OUT" "$SETS" "${SIM_SETTINGS[@]}" << 'EOF' | tee "$OUT/tables.md"
import json, os, sys
out, sets, settings = sys.argv[1], sys.argv[2].split(), sys.argv[3:]

def rate(name):
    path = os.path.join(out, "reports", name + ".json")
    if not os.path.exists(path):  # not reached: "–"
        return "–"
    with open(path) as f:
        return "%.1f" % (100.0 * json.load(f)["classification_rate"])

rows = [("procedural, 5-fold over 4 m tiles", "cv_procedural"),
        ("procedural, train seed s → test seed s + 100", "test_procedural_test"),
        ("photographs (even), 5-fold over 4 m tiles", "cv_photos_even"),
        ("photographs, train even → test odd photos", "test_photos_odd"),
        ("photographs, train even → test odd photos on another world", "test_yard_odd")]
print("| descriptor | drive, protocol | %s |" % " | ".join(settings))
print("| --- | --- |" + " ---: |" * len(settings))
for set in sets:
    for label, prefix in rows:
        print("| %s | %s | %s |" % (set, label, " | ".join(rate("%s_%s_%s" % (prefix, set, s)) for s in settings)))
EOF
