#!/usr/bin/env bash
# `shadowbench run --store` on lavapipe, against a SQLite file or the `postgres` fixture's server:
# two shards of one run group writing at once store every scenario once; a run killed with SIGKILL
# midway stays incomplete and leaves the store consistent; a store from a newer shadowbench and a
# store that cannot be opened are refused with exit code 5 and nothing written.
# Usage: store_e2e.sh SHADOWBENCH ROOT WORK sqlite|postgres [URI_FILE]
set -euo pipefail
sb=$1 root=$2 work=$3 backend=$4
rm -rf "$work" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
suite=$root/suites/smoke.json
cache=$work/reference-cache

source "$(dirname "${BASH_SOURCE[0]}")/e2e_helpers.sh"
store_backend "$backend" "${5:-}"
run() { "$sb" run "$suite" --cache "$cache" --store "$uri" "$@"; }

# Two shards at once, one run group.
run --shard 1/2 --run-group nightly-1 --out "$work/shard1" >"$work/shard1.log" 2>&1 &
first=$!
run --shard 2/2 --run-group nightly-1 --out "$work/shard2" >"$work/shard2.log" 2>&1 &
second=$!
# Two lavapipe processes on one machine's cores may push a cost control over its edge; what this test
# checks is the store, so a run that exits 1 (a gate's verdict) is as good as one that exits 0.
for p in "$first" "$second"; do
  set +e
  wait "$p"
  code=$?
  set -e
  if [[ $code -gt 1 ]]; then cat "$work/shard1.log" "$work/shard2.log"; exit 1; fi
done
grep -q '^stored: run ' "$work/shard1.log"
scenarios=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["scenarios"]))' "$suite")
test "$(q "SELECT COUNT(*) FROM runs WHERE run_group = 'nightly-1' AND complete = 1")" -eq 2
test "$(q "SELECT COUNT(*) FROM scenarios s JOIN runs r ON r.id = s.run_id WHERE r.run_group = 'nightly-1'")" -eq "$scenarios"
test "$(q "SELECT COUNT(DISTINCT s.suite || '/' || s.name) FROM scenarios s JOIN runs r ON r.id = s.run_id WHERE r.run_group = 'nightly-1'")" -eq "$scenarios"
# What the store holds is what report.json says.
python3 - "$work/shard1/report.json" "$work/shard2/report.json" >"$work/expected.txt" <<'PY'
import json, sys
for f in sys.argv[1:]:
    r = json.load(open(f))
    for s in r["scenarios"]:
        print(f'{r["run"]["group"]}|{s["suite"]}|{s["name"]}|{s["status"]}')
PY
q "SELECT r.run_group || '|' || s.suite || '|' || s.name || '|' || s.status FROM scenarios s JOIN runs r ON r.id = s.run_id" | sort >"$work/stored.txt"
sort "$work/expected.txt" | diff - "$work/stored.txt"
"$sb" store runs --store "$uri" | grep -c ' complete ' | grep -qx 2

# SIGKILL once the first scenario is stored.
run --run-group killed --out "$work/killed" >"$work/killed.log" 2>&1 &
victim=$!
for _ in $(seq 600); do
  stored=$(q "SELECT COUNT(*) FROM scenarios s JOIN runs r ON r.id = s.run_id WHERE r.run_group = 'killed'")
  [[ $stored -ge 1 ]] && break
  sleep 0.1
done
kill -9 "$victim"
wait "$victim" || true
test "$stored" -ge 1
test "$(q "SELECT complete FROM runs WHERE run_group = 'killed'")" -eq 0
if [[ $backend == sqlite ]]; then test "$(q 'PRAGMA integrity_check')" = ok; fi
"$sb" store runs --store "$uri" | grep -q ' incomplete '

# A store from a newer shadowbench: refused, and left as it was.
runs_before=$(q "SELECT COUNT(*) FROM runs")
q "INSERT INTO shadowbench_schema (version, applied_at, by_version) VALUES (99, '2030-01-01T00:00:00Z', '9.0.0')"
set +e
run --scenario jitter-flicker --out "$work/newer" >"$work/newer.log" 2>&1
code=$?
set -e
cat "$work/newer.log"
test "$code" -eq 5
grep -q 'written by a newer shadowbench' "$work/newer.log"
test "$(q "SELECT COUNT(*) FROM runs")" -eq "$runs_before"
test "$(q "SELECT MAX(version) FROM shadowbench_schema")" -eq 99
test ! -e "$work/newer/report.json"  # refused before any work

# A store that cannot be opened: exit 5 before any work.
if [[ $backend == sqlite ]]; then bad=$work/no/such/folder/results.sqlite; else bad=postgresql://nobody:secret@127.0.0.1:1/none; fi
set +e
"$sb" run "$suite" --cache "$cache" --store "$bad" --scenario jitter-flicker --out "$work/bad" >"$work/bad.log" 2>&1
code=$?
set -e
cat "$work/bad.log"
test "$code" -eq 5
grep -q 'error: --store' "$work/bad.log"
if grep -q secret "$work/bad.log"; then echo "the password leaked into a message"; exit 1; fi
echo "store e2e ($backend): ok"
