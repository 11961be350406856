#!/usr/bin/env bash
# report.html in a real browser: a real run of two small scenarios on lavapipe (one passing, one whose
# control lost its power), then headless Chromium opens report.html#selftest, where the report's own
# script checks that every image loaded, that each flip control switches renderer -> reference and
# back, and that no error or console.error happened; the verdict lands in the DOM. Chromium's own
# log must hold no console message either. Then the same checks must FAIL on a copy with an image
# deleted and on a copy whose flip control is broken, so a pass means something. The screenshot
# (report.png) stays in WORK as the test's artefact.
# Usage: browser_report_test.sh SHADOWBENCH_BINARY REPO_ROOT WORK_DIR
set -euo pipefail
sb=$1 root=$(cd "$2" && pwd)
mkdir -p "$3"
work=$(cd "$3" && pwd)  # absolute: it becomes a file:// URL
rm -rf "$work/out" "$work/broken-image" "$work/broken-flip" "$work/profiles"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache

# Exit 1 is expected: weak-control's control passes its gate (the gate lost its power).
set +e
"$sb" run "$root/suites/smoke.json" "$root/tests/data/suites/weak_control.json" --scenario '[jw]*' \
  --out "$work/out" --cache "$work/reference-cache" >"$work/run.log" 2>&1
code=$?
set -e
cat "$work/run.log"
[[ $code -eq 1 ]] || { echo "shadowbench run exited $code, expected 1" >&2; exit 1; }
for f in report.html report.json junit.xml benchmark.json; do [[ -s $work/out/$f ]] || { echo "no $f" >&2; exit 1; }; done
xmllint --noout --schema "$root/reports/tests/data/junit-jenkins.xsd" "$work/out/junit.xml"

source "$root/tests/chromium.sh"

# The real report: the self-test passes and Chromium logged no console message.
selftest "file://$work/out/report.html#selftest" report
grep -q 'data-verdict="pass"' "$work/report.dom.html" || { echo "report.html failed its self-test" >&2; exit 1; }
if grep -E 'CONSOLE|Uncaught' "$work/report.dom.html.log"; then echo "report.html wrote to the console" >&2; exit 1; fi
browse "$work/screenshot.out" --screenshot="$work/report.png" --window-size=1400,4000 "file://$work/out/report.html"
[[ -s $work/report.png ]] || { echo "no screenshot" >&2; exit 1; }

# A missing image must fail.
cp -r "$work/out" "$work/broken-image"
victim=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(r["scenarios"][0]["images"]["flip"])' "$work/out/report.json")
rm "$work/broken-image/$victim"
selftest "file://$work/broken-image/report.html#selftest" broken-image
grep -q 'data-verdict="fail"' "$work/broken-image.dom.html" || { echo "the self-test missed a missing image" >&2; exit 1; }
grep -q "image did not load: $victim" "$work/broken-image.dom.html"

# A flip control that does not flip must fail.
cp -r "$work/out" "$work/broken-flip"
sed -i 's/frame.addEventListener("click", toggle);//' "$work/broken-flip/report.html"
! cmp -s "$work/out/report.html" "$work/broken-flip/report.html" || { echo "could not break the flip control" >&2; exit 1; }
selftest "file://$work/broken-flip/report.html#selftest" broken-flip
grep -q 'data-verdict="fail"' "$work/broken-flip.dom.html" || { echo "the self-test missed a broken flip control" >&2; exit 1; }
grep -q 'flip control did not switch' "$work/broken-flip.dom.html"
echo "report.html passes in Chromium; screenshot: $work/report.png"
