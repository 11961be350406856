#!/usr/bin/env bash
# `shadowbench reference` on a full disk, made with `ulimit -f` (RLIMIT_FSIZE: shadowbench ignores
# SIGXFSZ, so a write past the limit fails with EFBIG as a full disk fails with ENOSPC). A cache
# entry that cannot be written: exit 3 with an error naming the cache and the reason, no entry and
# no temporary left, the entry stored before still served, and the next run renders a whole one.
# Copies to --out that cannot be written: exit 3, the copies of an earlier run byte for byte as they
# were, no temporary left. docs/reliability.md, "Faults: cache and writes".
set -euo pipefail
sb=$1 root=$2 work=$3
suite=$root/tests/data/suites/reference_small.json
rm -rf "$work" && mkdir -p "$work"
cache=$work/cache

source "$root/tests/e2e_helpers.sh"
# The same under a file size limit of $1 KiB. The output goes through a pipe, so the log itself is
# not cut short by the limit.
full() {
  local kib=$1
  shift
  set +e
  (ulimit -f "$kib" && exec "$@") 2>&1 | cat >"$work/log"
  code=${PIPESTATUS[0]}
  set -e
  cat "$work/log"
}

run "$sb" reference "$suite" --scenario ref-edge --cache "$cache" --threads 2
test "$code" -eq 0 || fail "storing ref-edge exited $code"
edge=$(sed -n 's/^ref-edge: rendered, 1 frame, //p' "$work/log")
test -n "$edge" || fail "no entry folder for ref-edge"

# 1 KiB: the lock file (empty) is written, the EXR (tens of KiB) is not.
full 1 "$sb" reference "$suite" --scenario ref-panes --cache "$cache" --threads 2
test "$code" -eq 3 || fail "a full disk while storing ref-panes exited $code, wanted 3 (153 is SIGXFSZ: the signal was not ignored)"
grep -q "^error: scenario ref-panes: the reference cache $cache cannot take the reference of ref-panes: .*File too large" "$work/log" ||
  fail "no error naming the cache and the reason"
entries=$(ls -A "$cache/reference")
test "$entries" = "$(basename "$edge")" || fail "the cache holds more than ref-edge's entry: $entries"

run "$sb" reference "$suite" --scenario 'ref-*' --cache "$cache" --out "$work/out" --threads 2
test "$code" -eq 0 || fail "the run after the full disk exited $code"
grep -q '^ref-panes: rendered' "$work/log" || fail "ref-panes was not rendered again"
grep -q '^ref-edge: from cache' "$work/log" || fail "ref-edge's entry, stored before the full disk, was not served"
cmp -s "$work/out/ref-panes/frame_00000.exr" "$(sed -n 's/^ref-panes: rendered, 1 frame, //p' "$work/log")/frame_00000.exr" ||
  fail "the copy of ref-panes differs from its entry"
sums=$(cd "$work/out" && sha256sum */*)

# Every entry comes from the cache; only the copies to --out meet the full disk.
full 1 "$sb" reference "$suite" --scenario 'ref-*' --cache "$cache" --out "$work/out" --threads 2
test "$code" -eq 3 || fail "a full disk while copying to --out exited $code, wanted 3"
grep -q "^error: scenario ref-panes: .*frame_00000.exr.*File too large" "$work/log" || fail "no error naming the copy and the reason"
test "$(cd "$work/out" && sha256sum */*)" = "$sums" || fail "the earlier copies in --out changed"
if find "$work/out" "$cache" -name '*.tmp*' | grep -q .; then fail "temporaries left: $(find "$work/out" "$cache" -name '*.tmp*')"; fi
echo "write faults e2e: ok"
