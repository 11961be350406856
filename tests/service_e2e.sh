#!/usr/bin/env bash
# The service end to end (docs/service.md): two runs of a smoke scenario uploaded to `shadowbench
# serve` on a loopback port with `shadowbench upload`; every answer of the read API checked against
# docs/api.yaml (tests/check_api.py); a repeated upload stored once, a wrong token refused, a
# non-loopback bind without a token refused; a stored report.html served sandboxed and working in
# headless Chromium.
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
# A stored report.html is the uploader's page on the dashboard's origin: it is served sandboxed, and
# still works there (its self-test: every image loads from the service, the flip control flips, no
# error or console message).
report=$url/api/runs/$run2/files/report.html
python3 -c 'import sys, urllib.request
policy = urllib.request.urlopen(sys.argv[1]).headers["Content-Security-Policy"]
assert policy.startswith("sandbox allow-scripts;") and "allow-same-origin" not in policy and "connect-src" not in policy, policy' "$report"
source "$root/tests/chromium.sh"
selftest "$report#selftest" served-report
grep -q 'data-verdict="pass"' "$work/served-report.dom.html" || { echo "the stored report.html failed its self-test" >&2; exit 1; }
if grep -E 'CONSOLE|Uncaught' "$work/served-report.dom.html.log"; then echo "the stored report.html wrote to the console" >&2; exit 1; fi
kill $server
wait $server || true
echo "service e2e: ok"
