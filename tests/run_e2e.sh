#!/usr/bin/env bash
# `shadowbench run` on lavapipe: the smoke suite exits 0 with every control failing as it should and
# writes a report that matches its schema and a junit.xml, with no message from the validation layer;
# a suite with a powerless control exits 1.
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work/out" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
# With the Vulkan validation layer on: the worker's count of its messages, at its exit, must be zero.
SHADOWBENCH_VALIDATION=1 "$sb" run "$root/suites/smoke.json" --out "$work/out/smoke" --cache "$work/reference-cache" 2>&1 | tee "$work/smoke.log"
grep -q '^pass  smoke/jitter-flicker' "$work/smoke.log"
grep -q '^validation layer: 0 errors, 0 warnings$' "$work/smoke.log"
python3 - "$root/reports/schema/report.schema.json" "$work/out/smoke/report.json" <<'PY'
import json, sys, jsonschema
schema, report = (json.load(open(p)) for p in sys.argv[1:3])
jsonschema.Draft202012Validator(schema).validate(report)
assert report["summary"] == {"pass": 4, "fail": 0, "inconclusive": 0, "error": 0}, report["summary"]
for s in report["scenarios"]:
    assert s["controls"] and all(c["verdict"] == "fails as expected" for c in s["controls"]), (s["name"], s["controls"])
    assert "shadows" in s["passes"], s["name"]
assert report["run"]["device"]["mesa_version"], "the Mesa version is recorded"
PY
grep -q '<testsuite name="smoke"' "$work/out/smoke/junit.xml"
set +e
"$sb" run "$root/tests/data/suites/weak_control.json" --out "$work/out/weak" --cache "$work/reference-cache" >"$work/weak.log" 2>&1
code=$?
set -e
cat "$work/weak.log"
test "$code" -eq 1
grep -q 'control tile-size passed' "$work/weak.log"
grep -q 'the gate lost its power' "$work/out/weak/junit.xml"
# Bad input: exit 2, naming the file.
set +e
"$sb" run "$root/tests/data/bad_suite.json" --out "$work/out/bad" >"$work/bad.log" 2>&1
code=$?
set -e
test "$code" -eq 2
grep -q 'bad_suite.json: scenarios\[0\]' "$work/bad.log"
