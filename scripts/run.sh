#!/usr/bin/env bash
# The main job: sets everything up and renders examples/cornell to
# out/cornell.hdr (rpict's pipeline habits: tpict at -ab 2, 2x2 samples per pixel,
# reduced with pfilt) and a PNG preview out/cornell.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc 2>/dev/null || echo 2)"
mkdir -p out
here=$(pwd)
(cd examples/cornell &&
  "$here/build/engine/programs/tpict" -vf cornell.vf -x 1024 -y 1024 -ab 2 -t 10 cornell.rad) |
  build/pfilt/pfilt -x /2 -y /2 -r .6 > out/cornell.hdr
build/rad/programs/ra_png out/cornell.hdr out/cornell.png
build/rad/programs/getinfo -d out/cornell.hdr
echo "wrote out/cornell.hdr and out/cornell.png"
