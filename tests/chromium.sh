# Sourced by the browser tests: headless Chromium, a fresh profile per page, nothing from the network.
# Needs $work (profiles and logs go there); sets $chromium.
#   browse OUTPUT_FILE CHROMIUM_ARGS...   Chromium's stdout to OUTPUT_FILE, its log to OUTPUT_FILE.log
#   selftest URL NAME                     the page's self-test (a #selftest URL) into $work/NAME.dom.html;
#                                         prints the verdict, fails unless the verdict element is there
chromium=$(command -v chromium || command -v chromium-browser || true)
[[ -n $chromium ]] || { echo "chromium not found: ci/setup installs it (ci/packages.txt)" >&2; exit 1; }
mkdir -p "$work/profiles"
browse_count=0
browse() {
  local out=$1
  shift
  browse_count=$((browse_count + 1))
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
    --disable-sync --no-first-run --user-data-dir="$work/profiles/$browse_count" --enable-logging=stderr --v=0 \
    --virtual-time-budget=10000 "$@" >"$out" 2>"$out.log" || true
}
selftest() {
  browse "$work/$2.dom.html" --dump-dom "$1"
  grep -q 'id="selftest-verdict"' "$work/$2.dom.html" || { echo "$2: no self-test verdict in the DOM" >&2; tail -n 20 "$work/$2.dom.html.log" >&2; return 1; }
  sed -n '/id="selftest-verdict"/,/<\/pre>/p' "$work/$2.dom.html"
}
