#!/usr/bin/env bash
# Renders the converged -ab 1 reference of tests/mist_conformance_test.cpp's
# ambient test with real Radiance: rpict at high -ad/-as and a fine -aa, four
# runs under other random numbers (-u+) averaged with pcomb, then prints
# rpict at the test's own settings against it (the pass marks).
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_converged.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
view="-vp 2 .2 1.6 -vd 0 1 -.15 -vh 75 -vv 65 -x 200 -y 200"
render="-ab 1 -av .02 .02 .02 -ms .05 -ps 1"
oconv volume.rad > volume.oct
args=()
for seed in 1 2 3 4; do
  # shellcheck disable=SC2086
  rpict $view $render -ad 2048 -as 512 -aa .08 -u+ volume.oct > "/tmp/volume_conv$seed.$$.hdr"
  args+=(-s .25 "/tmp/volume_conv$seed.$$.hdr")
done
pcomb "${args[@]}" > volume_ab1_converged.hdr
for run in 1 2 3; do
  # shellcheck disable=SC2086
  rpict $view $render -u+ volume.oct > "/tmp/volume_ab1.$$.hdr"
  echo "volume -ab 1: rpict against converged ($run): $("$build/pcompare/pcompare" -reduce 25 -tol 0.1 "/tmp/volume_ab1.$$.hdr" volume_ab1_converged.hdr | head -1)"
done
rm -f volume.oct /tmp/volume_conv?.$$.hdr "/tmp/volume_ab1.$$.hdr"
