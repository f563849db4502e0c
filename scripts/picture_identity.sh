#!/usr/bin/env bash
# Renders the shared scenes with tpict, apict and capict on one thread, at
# -ab 0 and -ab 1, and prints one checksum line per picture (capict's component
# buffers included); then the repository's own scenes with function
# patterns, textures, mixtures, data, pictures, text and skies
# (tests/data/patterns, tests/data/daylight). Run it with the programs of two
# builds and diff the outputs: a change that must not alter behaviour leaves
# them identical.
#
#   scripts/picture_identity.sh BIN_DIR [SHARED_DIR] > sums.txt
#
# BIN_DIR holds tpict, apict and capict (e.g. build/engine/programs);
# SHARED_DIR defaults to ../shared beside the checkout. Exits 77 without it.
set -euo pipefail
bin=$(cd "$1" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${2:-$root/../shared}
if [ ! -d "$shared/scenes" ]; then
  echo "picture_identity.sh: no scenes in $shared" >&2
  exit 77
fi
res=${CAPICT_IDENTITY_RES:-192}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The picture's checksum: the pixels and the header, without the lines that
# name the time (CAPDATE=, GMT=) or this run's temporary folder.
digest() {
  python3 -c 'import hashlib, sys
data = open(sys.argv[1], "rb").read()
head, sep, pixels = data.partition(b"\n\n")
lines = [l.replace(sys.argv[2].encode(), b"WORK") for l in head.split(b"\n")
         if not l.startswith((b"CAPDATE=", b"GMT="))]
print(hashlib.md5(b"\n".join(lines) + sep + pixels).hexdigest())' "$1" "$work"
}

# render NAME DIR VIEW... -- SCENE_FILES...: the three programs at -ab 0 and 1.
render() {
  local name=$1 dir=$2
  shift 2
  local view=()
  while [ "$1" != "--" ]; do view+=("$1"); shift; done
  shift
  for ab in 0 1; do
    for program in tpict apict capict; do
      extra=()
      [ "$program" = capict ] && extra=(-oc "$dir/buf")
      (cd "$dir" && "$bin/$program" -n 1 "${view[@]}" -ab "$ab" "${extra[@]}" "$@" < /dev/null > out.hdr)
      echo "$name -ab $ab $program $(digest "$dir/out.hdr")"
      if [ "$program" = capict ]; then
        for f in "$dir"/buf_*.hdr; do
          echo "$name -ab $ab capict $(basename "$f" .hdr) $(digest "$f")"
        done
        rm -f "$dir"/buf_*.hdr
      fi
    done
  done
}

for scene in cornell corridor library; do
  cp -r "$shared/scenes/$scene" "$work/"
  render "$scene" "$work/$scene" -vf "$scene.vf" -x "$res" -y "$res" -- "$scene.rad"
done

# Functions in every form (the pattern and daylight conformance scenes).
pres=${CAPICT_IDENTITY_PATTERN_RES:-128}
cp -r "$root/tests/data/patterns" "$root/tests/data/daylight" "$work/"
while read -r scene; do
  render "patterns/$scene" "$work/patterns" -vp 2 .2 1.8 -vd 0 1 -.35 -vh 75 -vv 65 -x "$pres" -y "$pres" \
    -ps 1 -pj 0 -dj 0 -- "$scene.rad"
done < "$root/tests/data/patterns/scenes.txt"
for sky in sky daylit; do
  render "daylight/$sky" "$work/daylight" -vp 2 3.5 1.4 -vd 0 -1 -.1 -vh 80 -vv 65 -x "$pres" -y "$pres" \
    -ps 1 -- room.rad "$sky.rad"
done
