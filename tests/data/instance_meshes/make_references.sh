#!/usr/bin/env bash
# Makes the test data of tests/instance_mesh_conformance_test.cpp with real
# Radiance (obj2mesh, oconv, rpict on PATH; RAYPATH holding Radiance's own
# library, for rayinit.cal): the meshes (obj2mesh), the frozen octrees the
# scene instances (oconv -f; holder.oct instances part.oct, so it comes
# first), rpict's reference picture, and rpict's agreement with itself under
# other random numbers (-u+), the figure the test's pass mark comes from.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh [capict build dir]
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../../build}
obj2mesh -a signmats.rad sign.obj sign.rtm
obj2mesh -a ballmats.rad ../meshes/smooth.obj ball.rtm
oconv -f part.rad > part.oct
oconv -f holder.rad > holder.oct
view="-vp 2 -.6 1.9 -vd 0 1 -.4 -vh 70 -vv 60 -x 200 -y 200"
render="-ab 0 -av .02 .02 .02 -ps 1 -pj 0 -dj 0"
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
