#!/usr/bin/env bash
# Makes the test data of tests/instance_conformance_test.cpp with real
# Radiance (oconv, rpict on PATH; RAYPATH holding Radiance's own library, for
# rayinit.cal): the frozen octrees the scene instances (oconv -f; room.oct
# instances chair.oct and lamp.oct, so they come first), rpict's reference
# picture, and rpict's agreement with itself under other random numbers
# (-u+), the figure the test's pass mark comes from.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
view="-vp 1 -5.5 3.5 -vd .1 1 -.55 -vh 62 -vv 52 -x 200 -y 200"
render="-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
oconv -f chair.rad > chair.oct
oconv -f lamp.rad > lamp.oct
oconv -f room.rad > room.oct
for scene in $(cat scenes.txt); do
  # The scene's own octree is made here, under a fixed name, so that the
  # header rpict copies from it does not change from run to run.
  oconv "$scene.rad" > "$scene.oct"
  [ -e "${scene}_rpict.hdr" ] || rpict $view $render "$scene.oct" > "${scene}_rpict.hdr"
  for run in 1 2 3; do
    rpict $view $render -u+ "$scene.oct" > "/tmp/${scene}_u.$$.hdr"
    echo "$scene: rpict -u+ against rpict: $("$build/pcompare/pcompare" "/tmp/${scene}_u.$$.hdr" "${scene}_rpict.hdr" | head -1)"
  done
  rm -f "$scene.oct" "/tmp/${scene}_u.$$.hdr"
done
# Bad input: two octrees that instance each other (cycle_a.oct -> cycle_b.oct
# -> cycle_a.oct). oconv reads only an instanced octree's bounds, so the
# cycle is made in three steps: a plain cycle_a.oct, cycle_b.oct instancing
# it, then cycle_a.oct again instancing cycle_b.oct.
printf 'void plastic p 0 0 5 .5 .5 .5 0 0\np sphere s 0 0 4 0 0 0 1\n' | oconv -f - > cycle_a.oct
printf 'void instance to_a 1 cycle_a.oct\n0\n0\n' | oconv -f - > cycle_b.oct
printf 'void instance to_b 1 cycle_b.oct\n0\n0\n' | oconv -f - > cycle_a.oct.new
mv cycle_a.oct.new cycle_a.oct
# An octree that records its scene file instead of holding its objects.
oconv chair.rad > chair_plain.oct
