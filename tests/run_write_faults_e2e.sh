#!/usr/bin/env bash
# `shadowbench run` with its run folder on a full disk: a tmpfs of its own, mounted in a user and
# mount namespace (no rights needed; exit 77, skipped, where the kernel allows no user namespace).
# `ulimit -f` cannot stand in here: lavapipe's device memory is a memfd, which RLIMIT_FSIZE caps too,
# and lavapipe dies of SIGBUS on its first allocation past the limit. A first run writes the folder;
# the disk is then filled to within the largest preview's pages and one more, enough for the previews
# and junit.xml, not for report.json (nor report.html or benchmark.json where they are larger). The
# second run passes its scenario, says which file it could not write and why, when it happens and at
# the end, exits 3, and leaves each file that cannot fit byte for byte the first run's, every JSON
# file and junit.xml whole, and no temporary. docs/reliability.md, "Faults:
# cache and writes".
set -euo pipefail
sb=$1 root=$2 work=$3
out=$work/out
if [[ ${SB_IN_NAMESPACE:-} != 1 ]]; then
  rm -rf "$work" && mkdir -p "$out"
  unshare --user --map-root-user --mount true 2>/dev/null || { echo "skipped: no user namespaces here"; exit 77; }
  exec env SB_IN_NAMESPACE=1 unshare --user --map-root-user --mount "$0" "$@"
fi
mount -t tmpfs -o size=1m tmpfs "$out"
export MESA_SHADER_CACHE_DIR=$work/mesa-cache
args=(run "$root/suites/smoke.json" --scenario penumbra-straight-edge --out "$out" --cache "$work/reference-cache")

fail() { echo "FAIL: $*"; exit 1; }

"$sb" "${args[@]}" >"$work/first.log" 2>&1 || { cat "$work/first.log"; fail "the first run failed"; }
declare -A before
for f in report.json report.html benchmark.json; do before[$f]=$(sha256sum <"$out/$f"); done

page=4096
# Each file is rewritten through a temporary beside it, so the free space must hold the largest of the
# previews and junit.xml once more: that, and a page, is left free; report.json must not fit in it.
pages() { echo $((($(stat -c %s "$1") + page - 1) / page)); }
largest=0
for f in "$out"/smoke/penumbra-straight-edge/*.png "$out/junit.xml"; do
  n=$(pages "$f")
  ((n > largest)) && largest=$n
done
slack=$((largest + 1))
(($(pages "$out/report.json") > slack)) || fail "report.json ($(pages "$out/report.json") pages) fits in the $slack pages left free: the test cannot fill the disk between them"
# A report file small enough to fit in the slack may be rewritten whole; only those that cannot fit
# must stay the first run's.
for f in "${!before[@]}"; do (($(pages "$out/$f") > slack)) || unset "before[$f]"; done
avail=$(df --output=avail -B1 "$out" | tail -n 1)
dd if=/dev/zero of="$out/filler" bs=$page count=$(((avail - slack * page) / page)) status=none 2>/dev/null || true

set +e
"$sb" "${args[@]}" >"$work/full.log" 2>&1
code=$?
set -e
cat "$work/full.log"
test "$code" -eq 3 || fail "a full disk while writing the report exited $code, wanted 3 (134 is an abort)"
grep -q '^pass  smoke/penumbra-straight-edge' "$work/full.log" || fail "the scenario did not pass: the previews should still fit"
grep -q "^error: the report files could not be written: $out/report.json: cannot write: No space left on device" "$work/full.log" ||
  fail "no error, when it happened, naming report.json and the reason"
grep -q "^error: the report files in $out lack results: " "$work/full.log" || fail "no error at the end of the run"
grep -q '^report: ' "$work/full.log" && fail "the run claimed a whole report"
for f in "${!before[@]}"; do test "$(sha256sum <"$out/$f")" = "${before[$f]}" || fail "$f is not the first run's"; done
python3 -c 'import json, sys; [json.load(open(f)) for f in sys.argv[1:]]' "$out/report.json" "$out/benchmark.json" || fail "a JSON report file is not whole"
xmllint --noout "$out/junit.xml" || fail "junit.xml is not whole"
if find "$out" -name '*.tmp.*' | grep -q .; then fail "temporaries left: $(find "$out" -name '*.tmp.*')"; fi
echo "run write faults e2e: ok"
