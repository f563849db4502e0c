#!/bin/bash
# The cost of the irradiance cache's ordered fill (-ao, on by default): each
# renderer at the paper's settings (1536x1536 cells -> 512x512 with
# pfilt -x /3 -y /3 -r .6; cornell -ab 2, corridor and library -ab 1),
# with -ao+ and -ao- side by side in one run: wall, user and system seconds,
# rays and cache records (the -t report), and the relative RMSE against the
# converged reference at 64x64 cells (pcompare -reduce 64).
#   bench/ordered_fill_bench.sh [BUILD_DIR] [THREADS] [SIZE]
# SIZE: output pixels a side (default 512; the reference is 512 wide, so the
# error is given only at 512). RENDERERS="tpict apict capict" and
# SCENES="cornell corridor library" by default; VARIANTS="+ -" (and old).
# PFILT, PCOMPARE: those programs (default: BUILD's).
# BEFORE=DIR adds a row "old" per renderer: DIR/PROGRAM without -ao (the
# programs of a build before the ordered fill).
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
THREADS=${2:-2}
SIZE=${3:-512}
SHARED=${CAPICT_SHARED:-$ROOT/../shared}
RENDERERS=${RENDERERS:-tpict apict capict}
CELLS=$((SIZE * 3))
OUT=$(mktemp -d "${TMPDIR:-/tmp}/ordered_fill.XXXXXX")
trap 'rm -rf "$OUT"' EXIT
printf '%-9s %-7s %-4s %8s %8s %7s %12s %8s %8s\n' scene program -ao wall_s user_s sys_s rays records rel_rmse
for scene in ${SCENES:-cornell corridor library}; do
  if [ "$scene" = cornell ]; then set -- -ab 2; else set -- -ab 1; fi
  for prog in $RENDERERS; do
    for ao in ${VARIANTS:-+ -} ${BEFORE:+old}; do
      pic=$OUT/${scene}_${prog}_$ao.hdr
      bin=$BUILD/engine/programs/$prog flag=-ao$ao
      if [ "$ao" = old ]; then bin=$BEFORE/$prog flag=-w; fi
      ( cd "$SHARED/scenes/$scene" &&
        /usr/bin/time -f '%e %U %S' -o "$OUT/time" "$bin" -vf $scene.vf \
          -x $CELLS -y $CELLS -n "$THREADS" -t 100000 $flag "$@" $scene.rad 2> "$OUT/report" > "$OUT/big.hdr" )
      "${PFILT:-$BUILD/pfilt/pfilt}" -x /3 -y /3 -r .6 "$OUT/big.hdr" > "$pic"
      read -r wall user sys < <(tail -1 "$OUT/time")
      rays=$(sed -n 's/^[a-z]*: \([0-9]*\) rays, 100.00%.*/\1/p' "$OUT/report" | tail -1)
      records=$(sed -n 's/^[a-z]*: ambient cache \([0-9]*\) records.*/\1/p' "$OUT/report" | tail -1)
      err=-
      ref=$SHARED/reference/${scene}_converged512.hdr
      if [ "$SIZE" = 512 ] && [ -f "$ref" ]; then
        err=$("${PCOMPARE:-$BUILD/pcompare/pcompare}" -reduce 64 "$pic" "$ref" | sed -n 's/.*rel_rmse=\([0-9.e+-]*\).*/\1/p' | head -1)
      fi
      printf '%-9s %-7s %-4s %8s %8s %7s %12s %8s %8s\n' "$scene" "$prog" "$ao" "$wall" "$user" "$sys" \
        "${rays:--}" "${records:--}" "${err:--}"
    done
  done
done
