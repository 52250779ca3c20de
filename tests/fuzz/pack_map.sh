#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# Packs a saved map directory into one fuzz_map input (fuzz_map.cpp): its files in fuzz_map's
# order, separated as it splits them; a missing file (objects.tif of a map without object
# classes) is packed empty.
#   tests/fuzz/pack_map.sh MAP_DIRECTORY > tests/fuzz/corpus/map/NAME
set -euo pipefail
dir=${1:?usage: pack_map.sh MAP_DIRECTORY}
first=1
for name in map.yaml terrain.tif objects.tif height.tif height_variance.tif observations.tif stamps.tif; do
  [[ $first == 1 ]] || printf '\n--- next file ---\n'
  first=0
  [[ -f $dir/$name ]] && cat "$dir/$name"
done
