#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# Trains the bundled models of the demo (cmake/demo.sh) on the bundled drive:
#   bash samples/models/train.sh TOOL [OUTPUT_DIR]     (default OUTPUT_DIR: samples/models)
# campus_lidar.forest: 10 trees on the 11 LiDAR features (Eq. 4.4) with the CRF of §5.3;
# campus_lbp.forest: 10 trees on LBP histograms of the camera patches (§4.5) of the same classes.
# Training is deterministic: tests/apps/test_bundled_models.cpp retrains both and compares bytes.
set -euo pipefail
tool="$1"
out="${2:-samples/models}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
drive="$root/samples/drives/campus_default"
config="$root/samples/config/fx6_dataset2.yaml"
mkdir -p "$out"
"$tool" train "$drive" -c "$config" --classes asphalt,cobblestones --trees 10 --spatial -o "$out/campus_lidar.forest"
"$tool" train "$drive" -c "$config" -f lbp --classes asphalt,cobblestones --trees 10 -o "$out/campus_lbp.forest"
