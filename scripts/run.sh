#!/usr/bin/env bash
# The main job: sets everything up and renders examples/cornell with capict,
# the project's own renderer (component-based adaptive sampling, -ab 2, on a
# 1024x1024 grid reduced with pfilt as rpict's pictures are), to
# out/cornell.hdr with a PNG preview out/cornell.png, and writes beside them
# out/cornell_sheet.png: what capict did (the composite, each component's
# light and each pass's sample map) from its EXR out/cornell.exr.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc 2>/dev/null || echo 2)"
mkdir -p out
here=$(pwd)
(cd examples/cornell &&
  "$here/build/engine/programs/capict" -vf cornell.vf -x 1024 -y 1024 -ab 2 -t 10 \
    -oe "$here/out/cornell.exr" cornell.rad) |
  build/pfilt/pfilt -x /2 -y /2 -r .6 > out/cornell.hdr
build/rad/programs/ra_png out/cornell.hdr out/cornell.png
build/rad/programs/capict_sheet out/cornell.exr out/cornell_sheet.png
build/rad/programs/getinfo -d out/cornell.hdr
echo "wrote out/cornell.hdr, out/cornell.png, out/cornell.exr and out/cornell_sheet.png"
