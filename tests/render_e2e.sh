#!/usr/bin/env bash
# `render` on the harness's frame loop: a delay_ms the harness applies around the renderer reaches
# timings.json, and rays_per_pixel is the metric's (rays per pixel that cast any, so at least 1).
# Usage: render_e2e.sh SHADOWBENCH SOURCE_DIR WORK
set -euo pipefail
sb=$1 root=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
source "$root/tests/e2e_helpers.sh"
run "$sb" render "$root/tests/data/suites/render_defects.json" --scenario delayed --out "$work/out"
[[ $code -eq 0 ]] || fail "render exited $code"
python3 - "$work/out" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
t = json.loads((out / "timings.json").read_text())
shadows = t["passes"]["shadows"]
assert len(shadows["samples_ms"]) == 2, shadows
assert min(shadows["samples_ms"]) >= 40, f"the 40 ms delay is missing: {shadows}"
c = t["counters"]
assert c["frames"] == 2 and c["rays_traced"] > 0, c
assert 1.0 <= c["rays_per_pixel"] <= 3.0, f"rays per casting pixel of an adaptive frame: {c['rays_per_pixel']}"
assert c["lights"][0]["rays_traced"] == c["rays_traced"], c
assert c["first_build"]["blas_built"] > 0, c
for k in range(2):
    assert (out / f"frame_{k:04d}.exr").stat().st_size > 0 and (out / f"frame_{k:04d}.png").stat().st_size > 0
print("shadows", shadows["samples_ms"], "rays_per_pixel", c["rays_per_pixel"])
PY
echo PASS
