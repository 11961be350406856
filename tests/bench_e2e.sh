#!/usr/bin/env bash
# ci/bench --quick on the build under test: every benchmark binary runs and writes Google Benchmark
# JSON with at least one result and no error (a benchmark that calls SkipWithError fails it), which
# `store bench` records as six passing scenarios.
# Usage: bench_e2e.sh SOURCE_DIR BUILD_DIR WORK
set -euo pipefail
root=$1 build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
source "$root/tests/e2e_helpers.sh"
run env BUILD_DIR="$build" BENCH_NO_BUILD=1 BENCH_OUT="$work/out" "$root/ci/bench" --quick
[[ $code -eq 0 ]] || fail "ci/bench --quick exited $code"
python3 - "$work/out" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
want = ["renderer_bench", "reference_bench", "flip_bench", "metrics_bench", "store_bench", "service_bench"]
for name in want:
    doc = json.loads((out / f"{name}.json").read_text())
    results = doc["benchmarks"]
    assert results, f"{name}: no benchmark ran"
    errors = [b["name"] for b in results if b.get("error_occurred")]
    assert not errors, f"{name}: {errors} failed"
    assert all(b.get("real_time", 0) > 0 for b in results), f"{name}: a benchmark with no time"
    print(f"{name}: {len(results)} benchmarks")
PY
# The store reads what every binary wrote: one scenario each, none an error.
"$build/shadowbench" store bench "$work/out" --store "$work/results.sqlite" | grep -q '^stored: run .*-bench in .* of 6 binaries' ||
  fail "store bench did not record the six binaries"
[[ $(sqlite3 "$work/results.sqlite" "SELECT COUNT(*) FROM scenarios WHERE suite = 'bench' AND status = 'pass'") -eq 6 ]] ||
  fail "a binary's benchmarks were stored as an error"
echo "PASS"
