#!/usr/bin/env bash
# `store bench`: a folder of Google Benchmark JSON becomes the run <run>-bench beside the run it was
# measured with, in a SQLite file or on the `postgres` fixture's server. A real benchmark binary's
# output is read (repetitions as samples, counters as metrics); a 30% step in a benchmark's time is
# found as a change point, and the same noise without the step finds none; recording a folder twice
# writes it once (and says so of one an earlier recording left incomplete); a malformed file is refused with exit code 2, naming the file and field, and the
# store is left as it was.
# Usage: store_bench_e2e.sh SHADOWBENCH FLIP_BENCH GOLDEN_REPORT WORK sqlite|postgres [URI_FILE]
set -euo pipefail
sb=$1 flip=$2 golden=$3 work=$4 backend=$5
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "${BASH_SOURCE[0]}")/e2e_helpers.sh"
store_backend "$backend" "${6:-}"

# A real binary's output, two repetitions, beside the golden report's run.
mkdir -p "$work/real"
"$flip" --benchmark_filter='Grey/320/180' --benchmark_min_time=0.01 --benchmark_repetitions=2 \
  --benchmark_out="$work/real/flip_bench.json" --benchmark_out_format=json >/dev/null 2>&1
mkdir -p "$work/run" && cp "$golden" "$work/run/report.json"
out=$("$sb" store bench "$work/real" --with-run "$work/run" --store "$uri")
echo "$out"
grep -q '^stored: run 20261213-165500-ab12-bench in .*, 1 benchmarks of 1 binaries' <<<"$out" || fail "not stored: $out"
row=$(q "SELECT run_group || ' ' || commit_sha || ' ' || branch || ' ' || cpu_model || ' ' || complete || ' ' || suites FROM runs WHERE id = '20261213-165500-ab12-bench'")
[[ $row == 'nightly-20261213 0123abcd main AMD EPYC 7B13 1 ["bench"]' ]] || fail "the bench run's identity is not the run's: $row"
samples=$(q "SELECT p.samples_ms FROM passes p JOIN scenarios s ON s.id = p.scenario_id WHERE s.run_id = '20261213-165500-ab12-bench' AND s.name = 'flip_bench'")
python3 -c "import json, sys; s = json.loads(sys.argv[1]); assert len(s) == 2 and all(x > 0 for x in s), s" "$samples" || fail "samples: $samples"
[[ $(q "SELECT COUNT(*) FROM metrics m JOIN scenarios s ON s.id = m.scenario_id WHERE s.run_id = '20261213-165500-ab12-bench' AND m.metric LIKE '%/Mpixels/s'") -eq 1 ]] ||
  fail "the Mpixels/s counter is not a metric"
again=$("$sb" store bench "$work/real" --with-run "$work/run" --store "$uri")
grep -q 'is already in .*: a run is stored once' <<<"$again" || fail "recorded twice: $again"
# One that an earlier recording left incomplete is said, exit 5, not taken for a stored run.
q "UPDATE runs SET complete = 0 WHERE id = '20261213-165500-ab12-bench'" >/dev/null
set +e
"$sb" store bench "$work/real" --with-run "$work/run" --store "$uri" 2>"$work/incomplete.log"
code=$?
set -e
[[ $code -eq 5 ]] && grep -q 'run 20261213-165500-ab12-bench is there but incomplete' "$work/incomplete.log" || fail "an incomplete run: exit $code"
q "UPDATE runs SET complete = 1 WHERE id = '20261213-165500-ab12-bench'" >/dev/null

# Sixteen nights of one benchmark from the real file's format: 2% noise, and on one branch a 30% step
# after the tenth. Each branch is a series of its own.
python3 - "$work/real/flip_bench.json" "$work/nights" <<'PY'
import copy, json, pathlib, random, sys
template = json.loads(pathlib.Path(sys.argv[1]).read_text())
rng = random.Random(7)
for branch, year, step in (("step", 2025, 1.3), ("flat", 2024, 1.0)):
    for night in range(16):
        doc = copy.deepcopy(template)
        doc["context"]["date"] = f"{year}-03-{night + 1:02d}T02:00:00+01:00"
        b = copy.deepcopy(doc["benchmarks"][0])
        b.update(name="BM_Nightly", run_name="BM_Nightly", repetitions=1, repetition_index=0, time_unit="us")
        b["real_time"] = b["cpu_time"] = 5000.0 * (step if night >= 10 else 1.0) * (1 + rng.gauss(0, 0.02))
        doc["benchmarks"] = [b]
        d = pathlib.Path(sys.argv[2]) / branch / f"{night:02d}"
        d.mkdir(parents=True)
        (d / "flip_bench.json").write_text(json.dumps(doc))
PY
for branch in step flat; do
  for d in "$work/nights/$branch"/*; do "$sb" store bench "$d" --branch "$branch" --store "$uri" >>"$work/$branch.log"; done
done
grep -q '^history: new step in bench/flip_bench pass_ms/BM_Nightly at run 2025-03-11T01:00:00Z-' "$work/step.log" ||
  { cat "$work/step.log"; fail "the 30% step was not found at the eleventh night"; }
! grep -q '^history: new' "$work/flat.log" || { cat "$work/flat.log"; fail "a flat series raised a finding"; }
"$sb" history --store "$uri" --suite bench --branch step | grep -q 'step at run 2025-03-11T01:00:00Z-' || fail "history does not list the step"

# A malformed file beside a good one: nothing is written.
runs=$(q "SELECT COUNT(*) FROM runs")
mkdir -p "$work/bad"
cp "$work/nights/flat/00/flip_bench.json" "$work/bad/a_bench.json"
python3 -c "
import json, sys
d = json.load(open(sys.argv[1])); d['benchmarks'][0]['time_unit'] = 'parsec'
json.dump(d, open(sys.argv[2], 'w'))" "$work/bad/a_bench.json" "$work/bad/b_bench.json"
set +e
"$sb" store bench "$work/bad" --store "$uri" 2>"$work/bad.log"
code=$?
"$sb" store bench "$work/none" --store "$uri" 2>"$work/none.log"
none=$?
set -e
[[ $code -eq 2 ]] || fail "a malformed file exited $code, not 2"
grep -q 'b_bench.json: benchmarks\[0\].time_unit: expected ns, us, ms or s, got "parsec"' "$work/bad.log" || { cat "$work/bad.log"; fail "the error does not name the field"; }
[[ $none -eq 2 ]] && grep -q 'none: not a folder' "$work/none.log" || fail "a missing folder: exit $none"
[[ $(q "SELECT COUNT(*) FROM runs") -eq $runs ]] || fail "a refused folder wrote a run"
echo "store bench e2e ($backend): ok"
