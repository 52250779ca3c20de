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
# 3. writes OUT/tables.md (also printed; tables_VARIANT_TAG.md for the variants below) from the JSON reports.
# Environment: PHOTOS (deep-pavements images/, default ../shared/data/deep-pavements/images beside
# the repository), SETS (default "ltp colour_texture lbp tsurf"), SIM_SETTINGS (default
# "morning midday dusk night"), SPEED (3), IMAGE_EVERY (8), PROCEDURAL (1; 0 skips the procedural
# drives, which the photographic worlds' camera block does not change), TRAIN_OPTIONS (more options of
# `pcl_terrain train`, e.g. "--balance" or "--tune --tile-size 4"; they are chosen on the training
# drive only) with TAG (a suffix naming those models and reports, e.g. _balance; required with
# TRAIN_OPTIONS), GENERAL (1: also a model of the even-photo drives of every setting of
# GENERAL_SETTINGS, default all four, together — Tab. 4.1's "general" —, tested on the odd-photo and
# yard drives of each setting of SIM_SETTINGS; it simulates the training drives it lacks),
# TRAIN_TILE_M (a world choice, not a method's: the even-photo training drive over a copy of
# campus_loop_photos.yaml whose ground_photos.tile_m is this, so that one lap shows more photos;
# its drive is photos_even_tileX, its models and reports are tagged _tileX; the test drives are
# unchanged),
# TRAIN_TEXTURE_SEEDS (a world choice too: one training lap per texture seed given, e.g. "7 8 9", each
# over a copy of campus_loop_photos.yaml — with TRAIN_TILE_M's tiles if set — whose texture_seed is
# that seed, so that each lap draws other photos; the laps are trained together; drives
# photos_even[_tileX]_tsN, models and reports tagged _ts7-8-9),
# CAMERA (a `camera` block, as a YAML flow mapping, for copies of both photographic worlds, e.g.
# "{response: srgb, auto_exposure: true, target_mean: 0.18, white_balance: grey_world}") with VARIANT
# (a suffix naming those drives, e.g. _grey_world; required with CAMERA).
# Re-running with the same OUT reuses the drives and reports already there. Needs bash and python3
# (standard library only).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/arguments.sh"

PHOTOS=${PHOTOS:-$REPO/../shared/data/deep-pavements/images}
SETS=${SETS:-ltp colour_texture lbp tsurf}
read -r -a SIM_SETTINGS <<< "${SIM_SETTINGS:-morning midday dusk night}"
SPEED=${SPEED:-3}
IMAGE_EVERY=${IMAGE_EVERY:-8}
PROCEDURAL=${PROCEDURAL:-1}
read -r -a TRAIN_OPTIONS <<< "${TRAIN_OPTIONS:-}"
TAG=${TAG:-}
GENERAL=${GENERAL:-0}
read -r -a GENERAL_SETTINGS <<< "${GENERAL_SETTINGS:-morning midday dusk night}"
TRAIN_TILE_M=${TRAIN_TILE_M:-}
TRAIN_TEXTURE_SEEDS=${TRAIN_TEXTURE_SEEDS:-}
CAMERA=${CAMERA:-}
VARIANT=${VARIANT:-}
[[ -z $CAMERA || -n $VARIANT ]] || { echo "$0: CAMERA needs a VARIANT naming its drives" >&2; exit 2; }
[[ ${#TRAIN_OPTIONS[@]} -eq 0 || -n $TAG ]] || { echo "$0: TRAIN_OPTIONS needs a TAG naming its models" >&2; exit 2; }
CONFIG=$REPO/samples/config/fx6_dataset2.yaml
declare -A SEED=([morning]=11 [midday]=12 [dusk]=13 [night]=14)
[[ -d $PHOTOS ]] || { echo "$0: no photographs at $PHOTOS; set PHOTOS to deep-pavements' images/ folder" >&2; exit 2; }

mkdir -p "$OUT/drives" "$OUT/reports" "$OUT/models" "$OUT/logs"
# A copy of a sample world with lines replaced: NAME SOURCE [PATTERN LINE]...; prints its path.
world_copy() {
  local copy=$OUT/worlds/$1.yaml
  mkdir -p "$OUT/worlds"
  cp "$REPO/samples/worlds/$2.yaml" "$copy"
  shift 2
  while (($#)); do
    grep -q "$1" "$copy" || { echo "$0: no line '$1' to change in $copy" >&2; exit 2; }
    awk -v pattern="$1" -v line="$2" '$0 ~ pattern { print line; next } { print }' "$copy" > "$copy.tmp"
    mv "$copy.tmp" "$copy"
    shift 2
  done
  echo "$copy"
}
LOOP_WORLD=$REPO/samples/worlds/campus_loop_photos.yaml
YARD_WORLD=$REPO/samples/worlds/campus_yard_photos.yaml
if [[ -n $CAMERA ]]; then
  LOOP_WORLD=$(world_copy "campus_loop_photos$VARIANT" campus_loop_photos "^camera:" "camera: $CAMERA")
  YARD_WORLD=$(world_copy "campus_yard_photos$VARIANT" campus_yard_photos "^camera:" "camera: $CAMERA")
fi
TRAIN=photos_even$VARIANT
TRAIN_WORLD=$LOOP_WORLD
TRAIN_LINES=()
if [[ -n $TRAIN_TILE_M$TRAIN_TEXTURE_SEEDS ]]; then
  [[ -z $CAMERA ]] || { echo "$0: the training world and CAMERA are measured one at a time" >&2; exit 2; }
fi
[[ -z $TRAIN_TEXTURE_SEEDS || $GENERAL != 1 ]] || { echo "$0: GENERAL takes one lap per setting, not TRAIN_TEXTURE_SEEDS" >&2; exit 2; }
if [[ -n $TRAIN_TILE_M ]]; then
  TRAIN=photos_even_tile$TRAIN_TILE_M
  TAG=${TAG}_tile$TRAIN_TILE_M
  TRAIN_LINES=("^  tile_m: " "  tile_m: $TRAIN_TILE_M")
  TRAIN_WORLD=$(world_copy "campus_loop_photos_tile$TRAIN_TILE_M" campus_loop_photos "${TRAIN_LINES[@]}")
fi
declare -A TRAIN_WORLDS=() # by texture seed
if [[ -n $TRAIN_TEXTURE_SEEDS ]]; then
  TAG=${TAG}_ts${TRAIN_TEXTURE_SEEDS// /-}
  for ts in $TRAIN_TEXTURE_SEEDS; do
    TRAIN_WORLDS[$ts]=$(world_copy "campus_loop_photos${TRAIN#photos_even}_ts$ts" campus_loop_photos "${TRAIN_LINES[@]}" "^texture_seed: " "texture_seed: $ts")
  done
fi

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
  train_drives=()
  if [[ -z $TRAIN_TEXTURE_SEEDS ]]; then
    simulate "${TRAIN}_$s" "$s" "$seed" "$TRAIN_WORLD" "${photos[@]}" --ground-photos-subset even
    train_drives=("$OUT/drives/${TRAIN}_$s")
  else
    for ts in $TRAIN_TEXTURE_SEEDS; do
      simulate "${TRAIN}_ts${ts}_$s" "$s" "$seed" "${TRAIN_WORLDS[$ts]}" "${photos[@]}" --ground-photos-subset even
      train_drives+=("$OUT/drives/${TRAIN}_ts${ts}_$s")
    done
  fi
  simulate "photos_odd${VARIANT}_$s" "$s" $((seed + 100)) "$LOOP_WORLD" "${photos[@]}" --ground-photos-subset odd
  simulate "yard_odd${VARIANT}_$s" "$s" $((seed + 200)) "$YARD_WORLD" "${photos[@]}" --ground-photos-subset odd
  for set in $SETS; do
    kinds=("$TRAIN")
    pairs=("$TRAIN photos_odd$VARIANT" "$TRAIN yard_odd$VARIANT")
    if [[ $PROCEDURAL == 1 ]]; then
      kinds+=(procedural)
      pairs+=("procedural procedural_test")
    fi
    for kind in "${kinds[@]}"; do
      [[ -z $TAG ]] || break # the cross-validation rows are of the default forest
      run "cv_${kind}_${set}_$s" "$OUT/reports/cv_${kind}_${set}_$s.json" evaluate "$OUT/drives/${kind}_$s" -f "$set" \
        -c "$CONFIG" --tile-size 4 -k 5 --report "$OUT/reports/cv_${kind}_${set}_$s.json"
    done
    for pair in "${pairs[@]}"; do
      read -r train test <<< "$pair"
      drives=("${train_drives[@]}")
      [[ $train != procedural ]] || drives=("$OUT/drives/procedural_$s")
      model=$OUT/models/${train}_${set}${TAG}_$s.forest
      run "train_${train}_${set}${TAG}_$s" "$model" train "${drives[@]}" -f "$set" -c "$CONFIG" "${TRAIN_OPTIONS[@]}" -o "$model"
      run "test_${test}_${set}${TAG}_$s" "$OUT/reports/test_${test}_${set}${TAG}_$s.json" evaluate --model "$model" \
        --test "$OUT/drives/${test}_$s" -c "$CONFIG" --report "$OUT/reports/test_${test}_${set}${TAG}_$s.json"
    done
  done
done

if [[ $GENERAL == 1 ]]; then
  general_drives=()
  for s in "${GENERAL_SETTINGS[@]}"; do
    simulate "${TRAIN}_$s" "$s" "${SEED[$s]}" "$TRAIN_WORLD" --ground-photos "$PHOTOS" --ground-photos-subset even
    general_drives+=("$OUT/drives/${TRAIN}_$s")
  done
  for set in $SETS; do
    model=$OUT/models/general${VARIANT}_${set}${TAG}.forest
    run "train_general${VARIANT}_${set}${TAG}" "$model" train "${general_drives[@]}" -f "$set" -c "$CONFIG" "${TRAIN_OPTIONS[@]}" -o "$model"
    for s in "${SIM_SETTINGS[@]}"; do
      for test in photos_odd$VARIANT yard_odd$VARIANT; do
        run "test_general_${test}_${set}${TAG}_$s" "$OUT/reports/test_general_${test}_${set}${TAG}_$s.json" evaluate \
          --model "$model" --test "$OUT/drives/${test}_$s" -c "$CONFIG" \
          --report "$OUT/reports/test_general_${test}_${set}${TAG}_$s.json"
      done
    done
  done
fi

python3 - "$OUT" "$SETS" "$TAG" "$GENERAL" "$VARIANT" "${SIM_SETTINGS[@]}" << 'EOF' | tee "$OUT/tables${VARIANT}${TAG}.md"
import json, os, sys
out, sets, tag, general, v, settings = sys.argv[1], sys.argv[2].split(), sys.argv[3], sys.argv[4] == "1", sys.argv[5], sys.argv[6:]

def rate(name):
    path = os.path.join(out, "reports", name + ".json")
    if not os.path.exists(path):  # not reached: "–"
        return "–"
    with open(path) as f:
        return "%.1f" % (100.0 * json.load(f)["classification_rate"])

rows = [("procedural, 5-fold over 4 m tiles", "cv_procedural"),
        ("procedural, train seed s → test seed s + 100", "test_procedural_test"),
        ("photographs (even), 5-fold over 4 m tiles", "cv_photos_even" + v),
        ("photographs, train even → test odd photos", "test_photos_odd" + v),
        ("photographs, train even → test odd photos on another world", "test_yard_odd" + v)]
if general:
    rows += [("photographs, general model (even, all settings) → test odd photos", "test_general_photos_odd" + v),
             ("photographs, general model (even, all settings) → test odd photos on another world", "test_general_yard_odd" + v)]
print("| descriptor | drive, protocol | %s |" % " | ".join(settings))
print("| --- | --- |" + " ---: |" * len(settings))
for set in sets:
    for label, prefix in rows:
        print("| %s%s | %s | %s |" % (set, tag, label, " | ".join(rate("%s_%s%s_%s" % (prefix, set, tag, s)) for s in settings)))
EOF
