#!/usr/bin/env bash
# The service end to end (docs/service.md): two runs of a smoke scenario uploaded to `shadowbench
# serve` on a loopback port with `shadowbench upload`; every answer of the read API checked against
# docs/api.yaml (tests/check_api.py); a repeated upload stored once, a wrong token refused, a
# non-loopback bind without a token refused.
# Usage: service_e2e.sh SHADOWBENCH ROOT WORK
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
for i in 1 2; do
  "$sb" run "$root/suites/smoke.json" --scenario jitter-flicker --out "$work/run$i" --cache "$work/reference-cache" --branch e2e >"$work/run$i.log" 2>&1
done
set +e
SHADOWBENCH_TOKEN= "$sb" serve --store "$work/open.sqlite" --bind 0.0.0.0 --port 0 >"$work/open.log" 2>&1
code=$?
set -e
test "$code" -eq 2
grep -q "needs a token" "$work/open.log"

export SHADOWBENCH_TOKEN=e2e-token-$RANDOM
"$sb" serve --store "$work/results.sqlite" --port 0 >"$work/serve.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 100); do grep -q "^serving" "$work/serve.log" && break; sleep 0.1; done
url=$(sed -n 's|^serving .* on \(http://[^/]*\)/.*|\1|p' "$work/serve.log")
test -n "$url"
"$sb" upload "$work/run1" --to "$url"
"$sb" upload "$work/run2" --to "$url"
"$sb" upload "$work/run1" --to "$url" 2>"$work/again.log"   # already there: exit 0, stored once
grep -q "409" "$work/again.log"
set +e
SHADOWBENCH_TOKEN=wrong "$sb" upload "$work/run2" --to "$url" 2>"$work/wrong.log"
code=$?
set -e
test "$code" -eq 2
grep -q "401" "$work/wrong.log"
run2=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['run']['id'])" "$work/run2/report.json")
python3 "$root/tests/check_api.py" "$url" "$run2" "$work/run2"
test "$(python3 -c 'import json,sys,urllib.request; print(len(json.load(urllib.request.urlopen(sys.argv[1] + "/api/runs"))))' "$url")" -eq 2
kill $server
wait $server || true
echo "service e2e: ok"
