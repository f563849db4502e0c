#!/usr/bin/env bash
# Renders the reference pictures of tests/tensor_conformance_test.cpp with
# real Radiance (rpict, oconv, pfilt on PATH; RAYPATH holding this folder and
# Radiance's library) and prints rpict's agreement with itself under other
# random numbers (-u+, three runs: the test's pass mark comes from the
# lowest), then the converged picture of the ambient test (-ab 1 at high
# -ad, no irradiance cache) and rpict's own -ab 1 at its defaults against it.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
view="-vf window.vf -x 200 -y 200"
render="-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
# The octree is made here, under a fixed name, so that the header rpict
# copies from it does not change from run to run.
oconv trees.rad > trees.oct
[ -e trees_rpict.hdr ] || rpict $view $render trees.oct > trees_rpict.hdr
for run in 1 2 3; do
  rpict $view $render -u+ trees.oct > "/tmp/trees_u.$$.hdr"
  echo "trees: rpict -u+ against rpict (run $run): $("$build/pcompare/pcompare" "/tmp/trees_u.$$.hdr" trees_rpict.hdr | head -1)"
done
rm -f "/tmp/trees_u.$$.hdr"
# The ambient reference: Monte Carlo without the cache (-aa 0) and many
# samples, 100x100 after a 2x2 reduction.
[ -e trees_converged.hdr ] ||
  rpict $view -ps 1 -ab 1 -aa 0 -ad 16384 -as 0 -av 0 0 0 trees.oct | pfilt -x /2 -y /2 -r .6 > trees_converged.hdr
rpict $view -ps 1 -ab 1 -av 0 0 0 trees.oct | pfilt -x /2 -y /2 -r .6 > "/tmp/trees_ab.$$.hdr"
echo "trees -ab 1: rpict at its defaults against converged: $("$build/pcompare/pcompare" -reduce 10 -tol 0.1 "/tmp/trees_ab.$$.hdr" trees_converged.hdr | head -1)"
rm -f "/tmp/trees_ab.$$.hdr" trees.oct
