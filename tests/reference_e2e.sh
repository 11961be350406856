#!/usr/bin/env bash
# `shadowbench reference`: writes each picked scenario's EXR and PNG, --scenario picks by glob, a second
# run takes every entry from the cache, a corrupted entry is rendered again (and only that one), a
# matched-mode scenario is refused by name (exit 3), a bad suite or a glob matching nothing exits 2.
set -euo pipefail
sb=$1 root=$2 work=$3
suite=$root/tests/data/suites/reference_small.json
rm -rf "$work" && mkdir -p "$work"
cache=$work/cache

source "$root/tests/e2e_helpers.sh"

run "$sb" reference "$suite" --scenario 'ref-*' --cache "$cache" --out "$work/out" --threads 2
test "$code" -eq 0 || fail "first run exited $code"
grep -q '^ref-panes: rendered, 1 frame, ' "$work/log" || fail "ref-panes not rendered"
grep -q '^ref-edge: rendered, 1 frame, ' "$work/log" || fail "ref-edge not rendered"
grep -q 'other-pillars' "$work/log" && fail "the glob picked other-pillars"
for s in ref-panes ref-edge; do
  # OpenEXR's magic number and the PNG signature, then the named channels in the EXR header.
  test "$(head -c 4 "$work/out/$s/frame_00000.exr" | od -An -tx1 | tr -d ' ')" = 762f3101 || fail "$s: not an EXR"
  test "$(head -c 8 "$work/out/$s/frame_00000.png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a || fail "$s: not a PNG"
  for c in V.0 V_stderr.0 hitT.0 coverage depth N.X P.Z; do
    grep -qaF "$c" "$work/out/$s/frame_00000.exr" || fail "$s: no channel $c"
  done
done
grep -q 'frame 0: V_stderr.0 mean [0-9.e-]* max [0-9.e-]*' "$work/log" || fail "no standard-error line"

run "$sb" reference "$suite" --scenario 'ref-*' --cache "$cache"
test "$code" -eq 0 || fail "second run exited $code"
grep -q '^ref-panes: from cache' "$work/log" || fail "ref-panes not from the cache"
grep -q '^ref-edge: from cache' "$work/log" || fail "ref-edge not from the cache"

# Damage one byte in the middle of ref-panes's EXR: that entry is rendered again, the other is kept.
entry=$(sed -n 's/^ref-panes: from cache, 1 frame, //p' "$work/log")
exr=$entry/frame_00000.exr
size=$(stat -c %s "$exr")
printf '\xff' | dd of="$exr" bs=1 seek=$((size / 2)) conv=notrunc status=none
run "$sb" reference "$suite" --scenario 'ref-*' --cache "$cache"
test "$code" -eq 0 || fail "run after damage exited $code"
grep -q '^ref-panes: rendered' "$work/log" || fail "the damaged entry was used"
grep -q '^ref-edge: from cache' "$work/log" || fail "the intact entry was rendered again"
cmp -s "$exr" "$work/out/ref-panes/frame_00000.exr" || fail "the re-rendered EXR differs from the first render"

run "$sb" reference "$suite" --scenario 'matched-*' --cache "$cache"
test "$code" -eq 3 || fail "a matched scenario exited $code, wanted 3"
grep -q 'error: scenario matched-edge: .*matched reference' "$work/log" || fail "the matched scenario was not named"

run "$sb" reference "$suite" --scenario 'none-*' --cache "$cache"
test "$code" -eq 2 || fail "a glob matching nothing exited $code, wanted 2"
grep -q 'no scenario matches "none-\*"' "$work/log" || fail "no message for the empty glob"

run "$sb" reference "$root/tests/data/bad_suite.json" --cache "$cache"
test "$code" -eq 2 || fail "a bad suite exited $code, wanted 2"
grep -q 'bad_suite.json: scenarios\[0\]' "$work/log" || fail "the bad suite's error is not named"
echo "reference e2e: ok"
