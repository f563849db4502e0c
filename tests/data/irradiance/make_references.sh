#!/usr/bin/env bash
# Renders the reference pictures of tests/irradiance_conformance_test.cpp with
# real Radiance (rpict, oconv on PATH; RAYPATH holding Radiance's own
# library, for rayinit.cal) and prints rpict's agreement with
# itself under other random numbers (-u+), the figure the test's pass marks
# come from (take the lowest of three runs).
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
# scenes.txt: one scene a line, its name then its view options.
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
render="-i -x 200 -y 200 -ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
while read -r scene view; do
  # The octree is made here, under a fixed name, so that the header rpict
  # copies from it does not change from run to run.
  oconv "$scene.rad" > "$scene.oct"
  [ -e "${scene}_rpict.hdr" ] || rpict $view $render "$scene.oct" > "${scene}_rpict.hdr"
  rpict $view $render -u+ "$scene.oct" > "/tmp/${scene}_u.$$.hdr"
  echo "$scene: rpict -u+ against rpict: $("$build/pcompare/pcompare" "/tmp/${scene}_u.$$.hdr" "${scene}_rpict.hdr" | head -1)"
  rm -f "$scene.oct" "/tmp/${scene}_u.$$.hdr"
done < scenes.txt
