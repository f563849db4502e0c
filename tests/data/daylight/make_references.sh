#!/usr/bin/env bash
# Renders the references of tests/daylight_conformance_test.cpp with real
# Radiance (rpict, oconv, pfilt, gensky, gendaylit on PATH; RAYPATH holding
# Radiance's own library, for rayinit.cal, skybright.cal and perezlum.cal),
# and prints rpict's own agreement (at the test's settings) with the
# converged picture: the pass marks' figures.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
view="-vp 2 3.5 1.4 -vd 0 -1 -.1 -vh 80 -vv 65 -x 384 -y 384 -ps 1"
converged="-ab 1 -aa .05 -ar 256 -ad 2048 -as 1024 -lw 1e-5"
for sky in sky daylit; do
  # A fixed octree name keeps the references' headers the same from run to run.
  oconv room.rad "$sky.rad" > "$sky.oct"
  [ -e "${sky}_converged.hdr" ] ||
    rpict $view $converged "$sky.oct" | pfilt -x /3 -y /3 -r .6 > "${sky}_converged.hdr"
  rpict $view -ab 1 "$sky.oct" | pfilt -x /3 -y /3 -r .6 > "/tmp/${sky}_ref.$$.hdr"
  echo "$sky: rpict -ab 1 against converged: $("$build/pcompare/pcompare" -reduce 32 -tol 0.1 \
    "/tmp/${sky}_ref.$$.hdr" "${sky}_converged.hdr" | head -1)"
  rm -f "$sky.oct" "/tmp/${sky}_ref.$$.hdr"
done
