#!/usr/bin/env bash
# Renders the reference pictures of tests/bsdf_conformance_test.cpp with real
# Radiance (rpict, oconv on PATH; RAYPATH holding this folder and Radiance's
# library, for rayinit.cal) and prints
# rpict's agreement with itself under other random numbers (-u+, three runs:
# the test's pass mark comes from the lowest), then the converged picture of
# the ambient test (-ab 1 at high -ad/-as, no irradiance cache) and rpict's
# own -ab 1 at its defaults against it.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
view="-vf window.vf -x 200 -y 200"
render="-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
for scene in window proxy; do
  # The octree is made here, under a fixed name, so that the header rpict
  # copies from it does not change from run to run.
  oconv "$scene.rad" > "$scene.oct"
  [ -e "${scene}_rpict.hdr" ] || rpict $view $render "$scene.oct" > "${scene}_rpict.hdr"
  for run in 1 2 3; do
    rpict $view $render -u+ "$scene.oct" > "/tmp/${scene}_u.$$.hdr"
    echo "$scene: rpict -u+ against rpict (run $run): $("$build/pcompare/pcompare" "/tmp/${scene}_u.$$.hdr" "${scene}_rpict.hdr" | head -1)"
  done
  rm -f "/tmp/${scene}_u.$$.hdr"
done
# The ambient reference: window.rad at -ab 1, Monte Carlo without the cache
# (-aa 0) and many samples, 100x100 after a 2x2 reduction.
oconv window.rad > window.oct
[ -e window_converged.hdr ] ||
  rpict -vf window.vf -x 200 -y 200 -ps 1 -ab 1 -aa 0 -ad 16384 -as 0 -av 0 0 0 window.oct |
  pfilt -x /2 -y /2 -r .6 > window_converged.hdr
rpict -vf window.vf -x 200 -y 200 -ps 1 -ab 1 -av 0 0 0 window.oct | pfilt -x /2 -y /2 -r .6 > "/tmp/window_ab.$$.hdr"
echo "window -ab 1: rpict at its defaults against converged: $("$build/pcompare/pcompare" -reduce 10 -tol 0.1 "/tmp/window_ab.$$.hdr" window_converged.hdr | head -1)"
rm -f "/tmp/window_ab.$$.hdr" window.oct proxy.oct
