#!/usr/bin/env bash
# Makes the meshes of tests/data/meshes with real obj2mesh, renders the
# reference pictures of tests/mesh_conformance_test.cpp with real rpict, and
# prints rpict's agreement with itself under other random numbers (-u+), the
# figure the test's pass marks come from.
# Usage: PATH=/path/to/radiance/bin:$PATH RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
for m in smooth flat tex torus soup farface; do obj2mesh -a mats.rad "$m.obj" "$m.rtm"; done
# obj2mesh -v's statistics (stderr), aliases among the materials, and a leaf
# of more than 511 triangles at the smallest cube size (-r 1).
for m in smooth flat tex torus soup; do obj2mesh -v -a mats.rad "$m.obj" /dev/null 2> "real_stats_$m.txt"; done
obj2mesh -v -a alias_mats.rad alias.obj alias.rtm 2> real_stats_alias.txt
obj2mesh -v -r 1 scatter.obj scatter_r1.rtm 2> real_stats_scatter_r1.txt
view="-vp 2 -.6 1.9 -vd 0 1 -.4 -vh 70 -vv 60 -x 200 -y 200"
render="-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
for scene in $(cat scenes.txt); do
  oconv "$scene.rad" > "$scene.oct"
  [ -e "${scene}_rpict.hdr" ] || rpict $view $render "$scene.oct" > "${scene}_rpict.hdr"
  rpict $view $render -u+ "$scene.oct" > "/tmp/${scene}_u.$$.hdr"
  echo "$scene: rpict -u+ against rpict: $("$build/pcompare/pcompare" "/tmp/${scene}_u.$$.hdr" "${scene}_rpict.hdr" | head -1)"
  rm -f "$scene.oct" "/tmp/${scene}_u.$$.hdr"
done
