#!/usr/bin/env bash
# `store import`: a baseline folder (made by `bless` from a finished run) comes into a SQLite store as
# one complete run holding each blessed scenario, with its blessing; importing it again writes
# nothing twice; `bless --store` records the reason in the store too; `store prune` needs a bound.
set -euo pipefail
sb=$1 golden=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/run"
cp "$golden" "$tmp/run/report.json"
store=$tmp/results.sqlite
"$sb" bless "$tmp/run" --why "first baseline" --by tester --baseline "$tmp/base" --store "$store"
test "$(sqlite3 "$store" "SELECT COUNT(*) FROM blessings WHERE why = 'first baseline' AND blessed_by = 'tester'")" -eq 2
out=$("$sb" store import "$tmp/base" --store "$store" --branch main --device "llvmpipe (LLVM 15.0.6, 256 bits)" --cpu-model "AMD EPYC 7B13")
echo "$out"
grep -q '^2 baselines imported as 1 runs' <<<"$out"
test "$(sqlite3 "$store" "SELECT complete || ' ' || branch || ' ' || cpu_model FROM runs WHERE id = 'import-20261213-165500-ab12'")" = "1 main AMD EPYC 7B13"
test "$(sqlite3 "$store" "SELECT COUNT(*) FROM scenarios WHERE run_id = 'import-20261213-165500-ab12'")" -eq 2
test "$(sqlite3 "$store" "SELECT suites FROM runs WHERE id = 'import-20261213-165500-ab12'")" = '["smoke"]'  # each suite once
test "$(sqlite3 "$store" "SELECT COUNT(*) FROM metrics m JOIN scenarios s ON s.id = m.scenario_id WHERE s.name = 'jitter-flicker'")" -gt 0
again=$("$sb" store import "$tmp/base" --store "$store")
grep -q '^0 baselines imported as 0 runs into .*; 2 already there' <<<"$again"
"$sb" store runs --store "$store" | grep -q '^import-20261213-165500-ab12  complete'
set +e
"$sb" store prune --store "$store" >/dev/null 2>&1
code=$?
"$sb" store import "$tmp/none" --store "$store" >"$tmp/none.log" 2>&1
none=$?
set -e
test "$code" -eq 2
test "$none" -eq 2 && grep -q "none: not a folder of baselines" "$tmp/none.log"
"$sb" store prune --keep-runs 1 --store "$store" | grep -q '^0 runs pruned'
echo "store import e2e: ok"
