#!/usr/bin/env bash
# Crash isolation and interruption (docs/reliability.md), on lavapipe:
# - a renderer that dies of SIGSEGV, and one that hangs in vkWaitForFences, each cost their own
#   scenario (`error`, with the signal or the watchdog and the worker's last output); the scenarios
#   after them pass in a new worker, and the reports hold all four;
# - SIGTERM and SIGINT midway: exit 143 and 130, the finished scenarios in valid reports marked
#   interrupted, no worker left behind;
# - kill -9 of the supervisor at any moment: report.json, junit.xml and report.html are whole (absent
#   or valid, never half-written, holding what was printed), and the worker dies with it.
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
cache=$work/reference-cache
schema=$root/reports/schema/report.schema.json
xsd=$root/reports/tests/data/junit-jenkins.xsd

# The report files of $1 are valid and hold exactly the scenarios named after it (in order).
check_reports() {
  local dir=$1
  shift
  python3 - "$schema" "$dir/report.json" "$@" <<'PY'
import json, sys, jsonschema
schema, report = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.Draft202012Validator(schema).validate(report)
names = [s["name"] for s in report["scenarios"]]
assert names == sys.argv[3:], (names, sys.argv[3:])
PY
  xmllint --noout --schema "$xsd" "$dir/junit.xml"
  grep -q '</html>' "$dir/report.html"
}

no_worker_left() {
  sleep 0.5
  if pgrep -f -- "--out $1 .*--worker" >/dev/null; then
    echo "a worker of $1 outlived its supervisor" >&2
    pgrep -af -- "--out $1 .*--worker" >&2
    return 1
  fi
}

echo "--- a crash and a hang cost one scenario each"
set +e
start=$SECONDS
# With the validation layer on: the worker that replaced the dead ones must end with no message of it.
SHADOWBENCH_VALIDATION=1 "$sb" run "$root/tests/data/suites/faults.json" --out "$work/faults" --cache "$cache" >"$work/faults.log" 2>&1
code=$?
set -e
cat "$work/faults.log"
test "$code" -eq 3
test $((SECONDS - start)) -lt 120
grep -q '^pass  faults/before' "$work/faults.log"
# Under AddressSanitizer (ci/sanitize) the SIGSEGV is reported and turned into an abort.
grep -Eq "^error  faults/crashes \([0-9]+ s\): the renderer's worker process killed by signal (11 \(SIGSEGV\)|6 \(SIGABRT\)) while running this scenario" "$work/faults.log"
grep -Eq '^error  faults/hangs \(1[0-9] s\): no result within 12 s \(time_limit_s 2 and a grace\): the worker was killed' "$work/faults.log"
grep -q '^pass  faults/after' "$work/faults.log"
grep -q '^validation layer: 0 errors, 0 warnings$' "$work/faults.log"
check_reports "$work/faults" before crashes hangs after
python3 - "$work/faults/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["summary"] == {"pass": 2, "fail": 0, "inconclusive": 0, "error": 2}, r["summary"]
assert r["exit_code"] == 3 and "interrupted_by" not in r["run"]
hangs = next(s for s in r["scenarios"] if s["name"] == "hangs")
assert 10 < hangs["seconds"] < 30, hangs["seconds"]
PY
no_worker_left "$work/faults"

# Runs the interrupt suite in the background until its third scenario has passed, while the fourth
# hangs; sends $1 and expects exit code $2.
interrupt() {
  local sig=$1 want=$2 out=$work/interrupt-$1
  "$sb" run "$root/tests/data/suites/interrupt.json" --out "$out" --cache "$cache" >"$out.log" 2>&1 &
  local pid=$!
  for _ in $(seq 600); do
    grep -q '^pass  interrupt/third' "$out.log" 2>/dev/null && break
    sleep 0.1
  done
  grep -q '^pass  interrupt/third' "$out.log"
  sleep 1
  kill "-$sig" "$pid"
  set +e
  wait "$pid"
  local code=$?
  set -e
  cat "$out.log"
  test "$code" -eq "$want"
  grep -q "^interrupted by SIG$sig: the 3 finished scenarios are in the reports" "$out.log"
  check_reports "$out" first second third
  python3 - "$out/report.json" "SIG$sig" "$want" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert r["run"]["interrupted_by"] == sys.argv[2] and r["exit_code"] == int(sys.argv[3]), r["run"]
assert r["run"]["end"], "an interrupted run has ended"
PY
  grep -q "interrupted by SIG$sig" "$out/report.html"
  no_worker_left "$out"
}
echo "--- SIGTERM"
interrupt TERM 143
echo "--- SIGINT"
interrupt INT 130

echo "--- kill -9 at any moment"
# From the first scenario's line on, the reports are rewritten after each scenario: kill the run at
# moments spread over those writes (each scenario takes a few tenths of a second here).
for delay in 0 0.03 0.07 0.12 0.2 0.3 0.45 0.7; do
  out=$work/kill-$delay
  "$sb" run "$root/tests/data/suites/interrupt.json" --out "$out" --cache "$cache" >"$out.log" 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    grep -q '^pass  interrupt/first' "$out.log" 2>/dev/null && break
    sleep 0.05
  done
  sleep "$delay"
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  printed=$(grep -c '^pass  ' "$out.log" || true)
  held=none
  if [[ -f $out/report.json ]]; then
    # Each result is printed, then written: the report holds every printed scenario but the last, at least.
    held=$(python3 - "$schema" "$out/report.json" "$printed" <<'PY'
import json, sys, jsonschema
schema, report = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.Draft202012Validator(schema).validate(report)
held, printed = len(report["scenarios"]), int(sys.argv[3])
assert printed - 1 <= held <= printed, (held, printed)
print(held)
PY
)
    # report.json is renamed into place first and the views after it: a kill between those renames
    # leaves the views of the first write absent, which is whole; present, each must be valid.
    if [[ -f $out/junit.xml ]]; then xmllint --noout --schema "$xsd" "$out/junit.xml" 2>/dev/null || { echo "$out/junit.xml: not valid" >&2; false; }; fi
    if [[ -f $out/report.html ]]; then grep -q '</html>' "$out/report.html" || { echo "$out/report.html: cut short" >&2; false; }; fi
  else
    test "$printed" -le 1
  fi
  leftovers=$( (find "$out" -maxdepth 1 -name '*.tmp*' 2>/dev/null || true) | wc -l)
  echo "killed ${delay}s after the first result: $printed printed, report.json holds $held, $leftovers temporary files left"
  no_worker_left "$out"
done
echo "isolation e2e: ok"
