#!/usr/bin/env bash
# ci/examples/local-shards, the examples' pipeline on one machine: two shards of the smoke suite at
# once, each uploading to a loopback service over its own PostgreSQL server, merged and gated by the
# history analysis of the group's runs, on two nights. Every scenario of each night is stored once,
# by the night's two shard runs, with the shards' report.html and benchmark.json; the merged report
# has every scenario in suite order; the gate passes.
# Usage: local_shards_e2e.sh SHADOWBENCH ROOT WORK
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
set +e
SHADOWBENCH=$sb "$root/ci/examples/local-shards" --shards 2 --suite "$root/suites/smoke.json" --nights 2 --work "$work/flow" --keep \
  >"$work/flow.log" 2>&1
code=$?
set -e
cat "$work/flow.log"
url=$(sed -n 's|^dashboard: \(http://[^/]*\)/ .*|\1|p' "$work/flow.log")
server=$(sed -n 's|.*stop it with: kill \([0-9]*\);.*|\1|p' "$work/flow.log")
cleanup() {
  [[ -n $server ]] && kill "$server" 2>/dev/null || true
  "$root/ci/postgres" stop "$work/flow/postgres" >/dev/null 2>&1 || true
}
trap cleanup EXIT
test "$code" -eq 0
test "$(grep -c '^night [12] (group local-.*): merged exit 0, 0 findings made by run group' "$work/flow.log")" -eq 2
python3 - "$url" "$work/flow" "$root/suites/smoke.json" <<'PY'
import json, sys, urllib.request
url, flow, suite = sys.argv[1:4]
doc = json.load(open(suite))
names = [s["name"] for s in doc["scenarios"]]
runs = json.load(urllib.request.urlopen(url + "/api/runs"))
groups = {}
for r in runs:
    groups.setdefault(r["group"], []).append(r)
assert len(groups) == 2 and all(len(g) == 2 for g in groups.values()), [(k, len(v)) for k, v in groups.items()]
for group, shard_runs in groups.items():
    stored = []
    for r in shard_runs:
        assert r["complete"], r
        detail = json.load(urllib.request.urlopen(url + "/api/runs/" + r["id"]))
        stored += list(detail["scenario_statuses"])
        # The upload kept the shard's report.html and benchmark.json as the run's artefacts.
        for f in ("report.html", "benchmark.json"):
            assert urllib.request.urlopen(url + "/api/runs/" + r["id"] + "/files/" + f).status == 200, (r["id"], f)
    assert sorted(stored) == sorted(doc["name"] + "/" + n for n in names), (group, stored)
for night in (1, 2):
    merged = json.load(open(f"{flow}/night{night}/merged/report.json"))
    assert [s["name"] for s in merged["scenarios"]] == names, night
    assert merged["exit_code"] == 0, merged["summary"]
print("local shards:", len(groups), "nights of 2 shards, every scenario stored once")
PY
echo "local shards e2e: ok"
