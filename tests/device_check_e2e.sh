#!/usr/bin/env bash
# ci/device-check on whatever device this machine has (lavapipe in CI), with one benchmark case: the
# script a GPU machine runs must work before one is at hand. Checks the table has every smoke
# scenario rendered, with its uploads path, and a shadow-pass rate.
set -euo pipefail
build_dir=$1 source_dir=$2 out=$3
rm -rf "$out"
log=$(BUILD_DIR=$build_dir OUT=$out BENCH_FILTER='BM_ShadowPass/cells:32/res:128/alpha:0' "$source_dir/ci/device-check" 2>&1) || {
  echo "$log"; echo "device-check exited non-zero"; exit 1; }
echo "$log"
scenarios=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["scenarios"]))' "$source_dir/suites/smoke.json")
ok=$(grep -c '^ok ' <<<"$log" || true)
[[ $ok == "$scenarios" ]] || { echo "expected $scenarios scenarios rendered, got $ok"; exit 1; }
rows=$(grep -cE ' (mapped|staged) +[0-9.]+ +[0-9.]+$' <<<"$log" || true)
[[ $rows == "$scenarios" ]] || { echo "expected $scenarios table rows with an uploads path and timings, got $rows"; exit 1; }
grep -qE '^BM_ShadowPass/cells:32/res:128/alpha:0.* [0-9.]+ Mrays/s$' <<<"$log" || { echo "no shadow-pass rate in the table"; exit 1; }
echo "device-check: ok"
