#!/usr/bin/env bash
# Renders the reference pictures of tests/dof_conformance_test.cpp with real
# Radiance (rpict, oconv on PATH; RAYPATH holding Radiance's own library):
# the scene with and without -pd, 3x3 samples per pixel of the test.
# Usage: RAYPATH=.:/path/to/radiance/lib ./make_references.sh
set -euo pipefail
cd "$(dirname "$0")"
view="-vp 0 0 0 -vd 0 4 0 -vh 40 -vv 20"
render="-x 360 -y 180 -ab 0 -av .05 .05 .05 -ps 1 -pj 0 -dj 0"
oconv dof.rad > dof.oct
rpict $view $render -pd .3 dof.oct > dof_pd_rpict.hdr
rpict $view $render dof.oct > dof_rpict.hdr
rm -f dof.oct
