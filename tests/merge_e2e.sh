#!/usr/bin/env bash
# `shadowbench merge`: two shards of the smoke suite, run at once into one store (each scenario
# stored once), joined into one run folder equal an unsharded run of the same build in statuses, quality metrics and quality verdicts (costs and ids may
# differ); shards of different run groups, or one shard twice, are refused with exit code 2.
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
suite=$root/suites/smoke.json
cache=$work/reference-cache
"$sb" run "$suite" --cache "$cache" --out "$work/all" >"$work/all.log" 2>&1 || { cat "$work/all.log"; exit 1; }
# The two shards run at once, as two CI runners would, writing to one store.
store=$work/results.sqlite
"$sb" run "$suite" --cache "$cache" --shard 1/2 --run-group g --store "$store" --out "$work/s1" >"$work/s1.log" 2>&1 &
first=$!
"$sb" run "$suite" --cache "$cache" --shard 2/2 --run-group g --store "$store" --out "$work/s2" >"$work/s2.log" 2>&1 &
second=$!
wait "$first" || { cat "$work/s1.log"; exit 1; }
wait "$second" || { cat "$work/s2.log"; exit 1; }
# Every scenario of the group stored once, by one of the two complete shards, as report.json says.
stored=$(sqlite3 "$store" "SELECT s.suite || '/' || s.name FROM scenarios s JOIN runs r ON r.id = s.run_id
                            WHERE r.run_group = 'g' AND r.complete = 1 ORDER BY 1")
reported=$(python3 -c 'import json, sys
print("\n".join(sorted(s["suite"] + "/" + s["name"] for d in sys.argv[1:] for s in json.load(open(d + "/report.json"))["scenarios"])))' "$work/s1" "$work/s2")
test "$stored" = "$reported" || { echo "store: $stored"; echo "reports: $reported"; exit 1; }
test "$(sqlite3 "$store" "SELECT count(*) FROM runs WHERE run_group = 'g' AND complete = 1")" -eq 2
"$sb" merge "$work/s1" "$work/s2" --out "$work/merged"
python3 - "$root/reports/schema/report.schema.json" "$work/all/report.json" "$work/merged/report.json" "$work/merged" <<'PY'
import json, os, sys, jsonschema
schema, whole, merged = (json.load(open(p)) for p in sys.argv[1:4])
folder = sys.argv[4]
jsonschema.Draft202012Validator(schema).validate(merged)
cost = ("pass_ms", "frame_ms", "as_build_ms")
def quality(report):
    out = {}
    for s in report["scenarios"]:
        metrics = {k: v for k, v in s["metrics"].items() if not k.startswith(cost)}
        gates = {g["name"]: g["status"] for g in s["gates"] if not g["metric"].startswith(cost)}
        controls = {c["name"]: {g["name"]: g["status"] for g in c["gates"] if not g["metric"].startswith(cost)} for c in s["controls"]}
        out[s["name"]] = (s["status"], metrics, gates, controls)
    return out
assert [s["name"] for s in merged["scenarios"]] == [s["name"] for s in whole["scenarios"]], "suite order"
a, b = quality(whole), quality(merged)
for name in a:
    assert a[name] == b[name], (name, a[name], b[name])
assert merged["summary"] == whole["summary"] and merged["exit_code"] == whole["exit_code"]
assert merged["run"]["group"] == "g" and merged["run"]["shard"] == "1/1"
for s in merged["scenarios"]:
    for role, path in s["images"].items():
        assert os.path.isfile(os.path.join(folder, path)), (s["name"], role, path)
print("merged equals unsharded:", len(a), "scenarios")
PY
xmllint --noout "$work/merged/junit.xml"
test -s "$work/merged/report.html"
test -s "$work/merged/benchmark.json"
# Refused: a shard of another run group, and one shard twice.
set +e
"$sb" merge "$work/s1" "$work/all" --out "$work/bad" >"$work/bad.log" 2>&1
code=$?
"$sb" merge "$work/s1" "$work/s1" --out "$work/twice" >"$work/twice.log" 2>&1
twice=$?
set -e
cat "$work/bad.log" "$work/twice.log"
test "$code" -eq 2 && grep -q 'run.group' "$work/bad.log"
test "$twice" -eq 2 && grep -q 'is also in' "$work/twice.log"
echo "merge e2e: ok"
