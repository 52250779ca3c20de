#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
# Runs the libFuzzer targets one after another on one core, each to a million executions or ten
# minutes, whichever comes first (docs/reliability.md, "Fuzzing runs"), and prints a Markdown row
# per target. New inputs collect in OUT/<target>/corpus (minimise them into tests/fuzz/corpus/
# with -merge=1); a crash, leak, timeout or over-budget allocation leaves its input in OUT/<target>/.
#   tests/fuzz/run_all.sh BUILD_DIR OUT_DIR [TARGET...]
# Budgets: every reader bounds its allocations by the input's size (input_limits.h; at most 88
# times the input, for a binary_compressed PCD), so an allocation above 256 MB from inputs of
# libFuzzer's few kB is a finding; the whole process may use 2 GB.
set -euo pipefail
build=${1:?usage: run_all.sh BUILD_DIR OUT_DIR [TARGET...]}
out=${2:?usage: run_all.sh BUILD_DIR OUT_DIR [TARGET...]}
shift 2
seeds=$(cd "$(dirname "$0")" && pwd)/corpus
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(fx6_stream pcd kitti model pipeline_config world label_map drive recording_index map)

echo "| target | executions | time (s) | exec/s | corpus (inputs / bytes) | cov | ft | crashes, leaks, OOMs, timeouts |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
for target in "${targets[@]}"; do
  mkdir -p "$out/$target/corpus"
  log=$out/$target.log
  start=$(date +%s)
  status=0
  nice -n 10 "$build/tests/fuzz/fuzz_$target" "$out/$target/corpus" "$seeds/$target" \
    -runs=1000000 -max_total_time=600 -rss_limit_mb=2048 -malloc_limit_mb=256 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$out/$target/" >"$log" 2>&1 || status=$?
  seconds=$(($(date +%s) - start))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corpus=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  findings=$(find "$out/$target" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'oom-*' -o -name 'timeout-*' -o -name 'slow-unit-*' -o -name 'malloc-*' \) | wc -l)
  echo "| \`$target\` | ${runs:-?} | $seconds | ${rate:-?} | ${corpus:-?} | ${cov:-?} | ${ft:-?} | $findings (exit $status) |"
done
