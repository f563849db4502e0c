#!/usr/bin/env bash
# The main job: sets everything up and makes the Cornell-box picture and a PNG
# preview in out/. Until the renderer lands, the picture is rpict's own render
# of examples/cornell (examples/cornell/rpict512.hdr), reduced with our pfilt.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc 2>/dev/null || echo 2)"
mkdir -p out
build/pfilt/pfilt -x /2 -y /2 -r .6 examples/cornell/rpict512.hdr > out/cornell.hdr
build/rad/programs/ra_png out/cornell.hdr out/cornell.png
build/rad/programs/getinfo -d out/cornell.hdr
echo "wrote out/cornell.hdr and out/cornell.png"
