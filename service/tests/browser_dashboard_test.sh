#!/usr/bin/env bash
# The dashboard (`shadowbench serve` at /) in a real browser, without the renderer: twelve synthetic
# runs made from reports/tests/data/golden_report.json (the shadow pass three times slower from the
# 7th, so the store finds a step; the 2nd without report.html) are uploaded over HTTP, then headless
# Chromium opens /#selftest, where the page's own script checks that the runs table has rows, that a
# chart drew its line, marks each finding, draws each gate's level and the seed spread as a band, that
# clicking a point opens its run, that every finding is listed, and that no error or console.error
# happened. Chromium's own log must hold no console
# message either. Then the self-test must FAIL on an empty store, and on the same data through a
# proxy serving a dashboard.js whose step marker, click on a point, gate level or seed band is broken, so a pass
# means something. The screenshot (dashboard.png) stays in WORK as the test's artefact.
# Usage: browser_dashboard_test.sh SHADOWBENCH_BINARY REPO_ROOT WORK_DIR
set -euo pipefail
sb=$1 root=$(cd "$2" && pwd)
mkdir -p "$3"
work=$(cd "$3" && pwd)
rm -rf "$work/profiles" "$work"/*.sqlite* "$work"/*.log "$work"/*.html "$work"/*.js "$work"/*.png

pids=()
# SIGTERM, then SIGKILL for any still there after 2 s: `serve` can hang in its SIGTERM handler (it waits
# for the accept loop on the thread the signal interrupted), and a test must not leave a server behind.
stop_all() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for _ in $(seq 20); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    ((alive)) || return 0
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
}
trap stop_all EXIT
url=""
serve() {  # serve STORE LOG: starts a service on a free port; sets url
  SHADOWBENCH_TOKEN=t "$sb" serve --store "$1" --port 0 >"$2" 2>&1 &
  pids+=($!)
  for _ in $(seq 100); do grep -q "^serving" "$2" && break; sleep 0.1; done
  url=$(sed -n 's|^serving .* on \(http://[^/]*\)/.*|\1|p' "$2")
  [[ -n $url ]] || { echo "the service did not start:" >&2; cat "$2" >&2; exit 1; }
}

source "$root/tests/chromium.sh"

serve "$work/store.sqlite" "$work/serve.log"
python3 - "$url" "$root/reports/tests/data/golden_report.json" <<'EOF'
import copy, datetime, json, random, sys, urllib.request
url, golden = sys.argv[1], json.load(open(sys.argv[2]))
ids = []
for i in range(12):
    r, rng = copy.deepcopy(golden), random.Random(i)
    noise = lambda: 1 + rng.uniform(-0.02, 0.02)
    start = datetime.datetime(2027, 1, 1, 2, 0) + datetime.timedelta(days=i)
    run = r["run"]
    run["id"] = start.strftime("%Y%m%d-%H%M%S-dash")
    run["group"] = "nightly-" + start.strftime("%Y%m%d")
    run["start"] = start.strftime("%Y-%m-%dT%H:%M:%SZ")
    run["end"] = (start + datetime.timedelta(seconds=100)).strftime("%Y-%m-%dT%H:%M:%SZ")
    run["commit"] = "%08x" % (0xabc000 + i)
    run["machine_workload_ms"] = {k: v * noise() for k, v in run["machine_workload_ms"].items()}
    r["exit_code"] = 1  # the golden run has a failing scenario
    for s in r["scenarios"]:
        shadows = s.get("passes", {}).get("shadows")
        if shadows:
            shadows["samples_ms"] = [v * (3 if i >= 6 else 1) * noise() for v in shadows["samples_ms"]]
            shadows["median_ms"] = sorted(shadows["samples_ms"])[len(shadows["samples_ms"]) // 2]
        for k, v in s.get("metrics", {}).items():
            if v is not None:
                s["metrics"][k] = v * noise()
        # The gated metric creeps up 4% a run: a drift for the chart to draw.
        for g in s.get("gates", []):
            if g.get("value") is not None:
                g["value"] *= (1 + 0.04 * i) * (1 + rng.uniform(-0.003, 0.003))
                s.setdefault("metrics", {})[g["metric"]] = g["value"]
                # Runs over several seed offsets record the metric's spread: the chart's band.
                s.setdefault("metric_spread", {})[g["metric"]] = 0.05 * g["value"]
        if shadows:  # a cost gate on the pass: its chart draws the gate's minimum change
            s["gates"].append({"name": "cost-shadows", "metric": "pass_ms/shadows", "comparison": "baseline", "threshold": 0.1,
                               "value": shadows["median_ms"], "status": "skipped", "reason": "no baseline"})
    parts = [("report", "report.json", "application/json", json.dumps(r))]
    if i != 1:
        parts.append(("artefact", "report.html", "text/html", "<!DOCTYPE html><title>%s</title><h1>run %s</h1>" % (run["id"], run["id"])))
    boundary = "sbdashboard%d" % i
    body = b"".join(b"--%s\r\nContent-Disposition: form-data; name=\"%s\"; filename=\"%s\"\r\nContent-Type: %s\r\n\r\n%s\r\n"
                    % (boundary.encode(), n.encode(), f.encode(), t.encode(), c.encode()) for n, f, t, c in parts) + b"--%s--\r\n" % boundary.encode()
    req = urllib.request.Request(url + "/api/runs", data=body, method="POST", headers={
        "Authorization": "Bearer t", "Content-Type": "multipart/form-data; boundary=" + boundary})
    with urllib.request.urlopen(req) as answer:
        assert answer.status == 201, answer.status
    ids.append(run["id"])
changes = json.load(urllib.request.urlopen(url + "/api/changes"))
steps = [c for c in changes if c["kind"] == "step" and c["series"] == "pass_ms/shadows"]
drifts = [c for c in changes if c["kind"] == "drift" and c["series"].startswith("temporal_std_excess/")]
assert steps and all(c["run"] == ids[6] for c in steps), "expected steps in pass_ms/shadows at %s, found %s" % (ids[6], changes)
assert drifts, "expected a drift in temporal_std_excess, found %s" % changes
print("uploaded %d runs; the store found %d findings: %d steps in pass_ms/shadows at run %s, %d drifts in temporal_std_excess" %
      (len(ids), len(changes), len(steps), ids[6], len(drifts)))
EOF

# Nothing outside the service: the only absolute URL in the page is SVG's namespace.
good=$url
curl -sf "$url/" >"$work/page.html"
curl -sf "$url/dashboard.js" >"$work/page.js"
curl -sf "$url/dashboard.css" >"$work/page.css"
if grep -hoE 'https?://[^"'\'' )]*' "$work"/page.* | grep -v '^http://www.w3.org/2000/svg$'; then echo "the dashboard names an outside resource" >&2; exit 1; fi
bytes=$(cat "$work"/page.* | wc -c)
curl -sf "$url/dashboard" | cmp -s - "$work/page.html" || { echo "/dashboard is not the page at /" >&2; exit 1; }

# The real data: the self-test passes and Chromium logged no console message.
began=$(date +%s%N)
selftest "$url/#selftest" dashboard
took_ms=$(( ($(date +%s%N) - began) / 1000000 ))
grep -q 'data-verdict="pass"' "$work/dashboard.dom.html" || { echo "the dashboard failed its self-test" >&2; exit 1; }
if grep -E 'CONSOLE|Uncaught' "$work/dashboard.dom.html.log"; then echo "the dashboard wrote to the console" >&2; exit 1; fi
grep -q '12 runs, 11 report links' "$work/dashboard.dom.html" || { echo "expected 12 runs, 11 of them with report.html" >&2; exit 1; }
grep -qE '[1-9][0-9]* step markers, [1-9][0-9]* drift markers' "$work/dashboard.dom.html" || { echo "no step or no drift marker drawn" >&2; exit 1; }
grep -qE '[2-9][0-9]* threshold lines, [1-9][0-9]* seed-spread bands' "$work/dashboard.dom.html" || { echo "no threshold line or no seed-spread band drawn" >&2; exit 1; }
browse "$work/screenshot.out" --screenshot="$work/dashboard.png" --window-size=1400,1800 "$url/#scenario/smoke/jitter-flicker"
[[ -s $work/dashboard.png ]] || { echo "no screenshot" >&2; exit 1; }

# An empty store must fail: no rows, nothing to chart.
serve "$work/empty.sqlite" "$work/empty.log"
selftest "$url/#selftest" empty
grep -q 'data-verdict="fail"' "$work/empty.dom.html" || { echo "the self-test passed on an empty store" >&2; exit 1; }
grep -q 'the runs table has no rows' "$work/empty.dom.html"

# The same data with a broken dashboard.js, served by a proxy in front of the real service.
broken() {  # broken NAME SED_EXPRESSION EXPECTED_PROBLEM
  sed "$2" "$work/page.js" >"$work/$1.js"
  ! cmp -s "$work/page.js" "$work/$1.js" || { echo "could not break $1" >&2; exit 1; }
  python3 - "$good" "$work/$1.js" >"$work/$1-proxy.log" 2>&1 <<'EOF' &
import http.server, sys, urllib.error, urllib.request
upstream, script = sys.argv[1], open(sys.argv[2], "rb").read()
class Proxy(http.server.BaseHTTPRequestHandler):
    def do_GET(self):
        try:
            answer = urllib.request.urlopen(upstream + self.path)
        except urllib.error.HTTPError as e:
            answer = e
        body = answer.read()
        if self.path == "/dashboard.js":
            body = script
        self.send_response(answer.status)
        for h in ("Content-Type", "Content-Security-Policy"):
            if answer.headers.get(h):
                self.send_header(h, answer.headers[h])
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)
    def log_message(self, *args):
        pass
server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Proxy)
print("serving on http://127.0.0.1:%d/" % server.server_address[1], flush=True)
server.serve_forever()
EOF
  pids+=($!)
  local proxy=""
  for _ in $(seq 100); do proxy=$(sed -n 's|^serving on \(http://[^/]*\)/.*|\1|p' "$work/$1-proxy.log"); [[ -n $proxy ]] && break; sleep 0.1; done
  [[ -n $proxy ]] || { echo "the proxy did not start" >&2; cat "$work/$1-proxy.log" >&2; exit 1; }
  selftest "$proxy/#selftest" "$1"
  grep -q 'data-verdict="fail"' "$work/$1.dom.html" || { echo "the self-test missed $1" >&2; exit 1; }
  grep -q "$3" "$work/$1.dom.html" || { echo "$1: expected \"$3\" among the problems" >&2; exit 1; }
}
broken broken-step 's/class: "cp-step"/class: "cp-gone"/' 'the data has a step but no chart marks one'
broken broken-click 's/^      openRun(p.run);$//' 'clicking a chart point did nothing'
broken broken-threshold 's/class: "threshold", x1/class: "threshold-gone", x1/' 'has no line for its gate'
broken broken-band 's/class: "spread", d:/class: "spread-gone", d:/' 'has no seed-spread band'

echo "the dashboard passes in Chromium: $bytes bytes (page, script, styles); /#selftest took ${took_ms} ms in Chromium, start to exit; screenshot: $work/dashboard.png"
