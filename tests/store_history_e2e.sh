#!/usr/bin/env bash
# Cost gates and the history analysis from the store: ten runs of the smoke suite into one store
# with --baseline-from-store; runs 6 to 10 with a real slowdown of the shadow pass (translucency-layers
# traces each shadow ray nine times, renderer.debug.retrace 8). The history cost gate must fail on runs
# 6 to 10 and on nothing else: runs 1 to 5 have too short a history (skipped; a gate needs 5 earlier
# runs), and a run whose gate failed is no baseline, so runs 7 to 10 still compare with runs 1 to 5.
# (A healthy run judged against only 5 earlier ones is not asserted: on this VM the pass time shifted
# by up to 30% between fresh processes, docs/history.md.) The history analysis (docs/history.md) must
# find one step, at run 6, on that
# scenario's pass_ms/shadows (and its ratio to the machine workload, pass_ratio/shadows), and no
# change point or drift on any gated metric or on another scenario's costs against the machine
# workload (raw costs may move with the machine, and the slowed scenario's other passes with it,
# see below); `history --after RUN5` exits 1 on it, and the shadow series have
# nothing newer than run 6.
# Usage: store_history_e2e.sh SHADOWBENCH ROOT WORK sqlite|postgres [URI_FILE]
set -euo pipefail
sb=$1 root=$2 work=$3 backend=$4
rm -rf "$work" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
source "$(dirname "${BASH_SOURCE[0]}")/e2e_helpers.sh"
store_backend "$backend" "${5:-}"
# The same suite (same name, so the same series) healthy and slowed; 32 frames so that each run's
# lower-quartile frame time is steady (docs/harness.md, "Cost gates from history").
python3 - "$root/suites/smoke.json" "$work" <<'PY'
import json, sys
suite = json.load(open(sys.argv[1]))
for s in suite["scenarios"]:
    if s["name"] == "translucency-layers":
        s["frames"] = 32
json.dump(suite, open(sys.argv[2] + "/healthy.json", "w"))
for s in suite["scenarios"]:
    if s["name"] == "translucency-layers":
        s.setdefault("renderer", {}).setdefault("debug", {})["retrace"] = 8
json.dump(suite, open(sys.argv[2] + "/slow.json", "w"))
PY
# The smoke suite's scenes are procedural: its copies need no assets beside them.
for i in 1 2 3 4 5 6 7 8 9 10; do
  suite=$work/healthy.json
  [[ $i -ge 6 ]] && suite=$work/slow.json
  set +e
  "$sb" run "$suite" --out "$work/run$i" --cache "$work/reference-cache" --store "$uri" --baseline-from-store --branch e2e >"$work/run$i.log" 2>&1
  code=$?
  set -e
  echo "run $i: exit $code"
  grep -E '^(pass|fail|inconclusive|error) |gate shadow-cost' "$work/run$i.log" || true
  # A folder baseline beside the suites too: the gates must not read it, nor the report show it.
  if [[ $i -eq 1 ]]; then "$sb" bless "$work/run1" --why "a folder baseline the store's runs must ignore" --all >/dev/null; fi
done
test -d "$work/baselines/smoke"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
for i in range(1, 11):
    report = json.load(open(f"{work}/run{i}/report.json"))
    assert report["run"]["machine_workload_ms"]["renderer"] > 0 and report["run"]["machine_workload_ms"]["reference"] > 0, report["run"]
    s = next(s for s in report["scenarios"] if s["name"] == "translucency-layers")
    gate = next(g for g in s["gates"] if g["name"] == "shadow-cost")
    want = "fail" if i >= 6 else "skipped"
    assert gate["status"] == want, (i, gate)
    # Nothing else fails: every other gate of every scenario passes in every run, and the healthy
    # runs' controls fail as they should.
    for sc in report["scenarios"]:
        for g in sc["gates"]:
            if (sc["name"], g["name"]) != ("translucency-layers", "shadow-cost"):
                assert g["status"] in ("pass", "skipped"), (i, sc["name"], g)
        if i <= 5:
            assert all(c["verdict"] == "fails as expected" for c in sc["controls"]), (i, sc["name"], sc["controls"])
    # The report shows the baseline the gates compared with: the store's history (its failed runs
    # left out), never the folder baseline.
    for sc in report["scenarios"]:
        b, runs = sc["baseline"], min(i - 1, 5) if sc["name"] == "translucency-layers" else i - 1
        if i == 1:
            assert b is None, (i, sc["name"], b)
        else:
            assert b is not None and b["from_history"] and b["history_runs"] == runs, (i, sc["name"], runs, b)
            assert b["why"] != "a folder baseline the store's runs must ignore", (i, sc["name"], b)
            assert "shadows" in b["pass_median_ms"], (i, sc["name"], b)
    print(f"run {i}: shadow-cost {gate['status']}: {gate['reason']}")
PY
run_id() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['run']['id'])" "$work/run$1/report.json"; }
set +e
"$sb" history --store "$uri" --json --after "$(run_id 5)" >"$work/findings.json"
code=$?
"$sb" history --store "$uri" --after "$(run_id 6)" --metric 'pass_*/shadows' >"$work/history-after6.txt"
code6=$?
set -e
"$sb" history --store "$uri" --scenario translucency-layers | tee "$work/history.txt"
echo "history --after run 5: exit $code; --after run 6, shadow series: exit $code6"
test "$code" -eq 1
test "$code6" -eq 0
python3 - "$work/findings.json" "$(run_id 6)" <<'PY'
import json, sys
findings, run6 = json.load(open(sys.argv[1])), sys.argv[2]
for f in findings:
    print(f"{f['scenario']} {f['series']}: {f['kind']} at {f['run']} ({f['before']:.3g} -> {f['after']:.3g}, p = {f['p_value']:.2g})")
got = {(f["scenario"], f["series"], f["kind"], f["run"]) for f in findings}
want = {("translucency-layers", "pass_ms/shadows", "step", run6), ("translucency-layers", "pass_ratio/shadows", "step", run6)}
assert want <= got, got
shadows = [f for f in findings if f["series"].endswith("/shadows")]
assert len(shadows) == 2 and all(f["relative"] > 1.0 for f in shadows), "the shadow pass is several times slower"
# Nothing else moved but the machine. No gated metric anywhere, and no cost against the machine
# workload (pass_ratio/*) outside the slowed scenario. Raw pass times (pass_ms/*) of the other
# scenarios may step: this VM's speed shifts between processes (in one CI run every other
# scenario's G-buffer pass got 40 to 70% slower from run 7), and that is what the ratio series are
# for (their ratios did not move). The slowed scenario's other passes may move with it: after a
# shadow pass four times longer, lavapipe ran its G-buffer and TLAS passes 20 to 30% faster in some
# runs, a real change of what is measured.
for f in findings:
    if f["scenario"] == "translucency-layers":
        assert f["series"].startswith("pass_"), f
    else:
        assert f["series"].startswith("pass_ms/"), f
PY
grep -q "pass_ms/shadows:" "$work/history.txt"
echo "store history e2e ($backend): ok"
