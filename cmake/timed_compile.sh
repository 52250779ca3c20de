#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
#
# A compiler (or linker) launcher that measures: runs the command under /usr/bin/time and appends
# "user-seconds sys-seconds source-or-output" to $PCL_TERRAIN_TIME_LOG. Used to find where a cold
# build spends its CPU (docs/performance.md, "Build and test time"):
#   CCACHE_DISABLE=1 PCL_TERRAIN_TIME_LOG=/tmp/tu.log cmake -S . -B build-timed \
#     -DCMAKE_CXX_COMPILER_LAUNCHER=$PWD/cmake/timed_compile.sh \
#     -DCMAKE_CXX_LINKER_LAUNCHER=$PWD/cmake/timed_compile.sh ...
set -uo pipefail
log="${PCL_TERRAIN_TIME_LOG:-/tmp/pcl_terrain_time.log}"
source=""
output=""
previous=""
for arg in "$@"; do
  case "$previous" in
    -c) source="$arg" ;;
    -o) output="$arg" ;;
  esac
  previous="$arg"
done
what="${source:-link:$output}"
times="$(mktemp)"
/usr/bin/time -f "%U %S" -o "$times" "$@"
status=$?
echo "$(tail -n 1 "$times") $what" >> "$log"
rm -f "$times"
exit "$status"
