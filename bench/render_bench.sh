#!/usr/bin/env bash
# Times tpict against real rpict, side by side, on the -ab 0 reference command
# lines of the three shared scenes (../shared/reference/README.md):
#   rpict -vf NAME.vf -x 512 -y 512 -ps 1 -pj 0 -dj 0 -ab 0 NAME.oct
# Ours reads NAME.rad directly (its time includes parsing); rpict's octree is
# built beforehand with oconv and not timed. Also times tpict on one thread.
# Usage: bench/render_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
tpict=$here/build/engine/programs/tpict
shared=$here/../shared
rbin=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[[ -x $tpict ]] || { echo "build tpict first ($tpict)" >&2; exit 1; }
[[ -d $shared/scenes ]] || { echo "no ../shared/scenes" >&2; exit 1; }
have_rpict=0
[[ -x $rbin/rpict && -x $rbin/oconv ]] && have_rpict=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

best_time() {  # best_time DIR CMD...: best wall seconds of $repeats runs, run in DIR
  local dir=$1 best=""
  shift
  for ((i = 0; i < repeats; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    (cd "$dir" && "$@" > /dev/null 2>&1)
    t1=$(date +%s.%N)
    best=$(awk -v a="$t0" -v b="$t1" -v best="$best" \
      'BEGIN { d = b - a; if (best == "" || d < best) best = d; printf "%.3f", best }')
  done
  echo "$best"
}

opts="-x 512 -y 512 -ps 1 -pj 0 -dj 0 -ab 0"
printf '| scene | tpict 2 threads (s) | tpict 1 thread (s) | rpict (s) | ratio 1 thread / rpict |\n|---|---|---|---|---|\n'
for name in cornell corridor library; do
  dir=$shared/scenes/$name
  # shellcheck disable=SC2086
  t2=$(best_time "$dir" "$tpict" -n 2 -vf $name.vf $opts $name.rad)
  # shellcheck disable=SC2086
  t1=$(best_time "$dir" "$tpict" -n 1 -vf $name.vf $opts $name.rad)
  tr="-" ratio="-"
  if ((have_rpict)); then
    # oconv runs the scenes' !genbox/!xform lines: Radiance's own must be on PATH.
    (cd "$dir" && PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} "$rbin/oconv" $name.rad > "$work/$name.oct")
    # shellcheck disable=SC2086
    # Like rpict after a plain oconv, this re-reads the scene files (and runs their commands).
    tr=$(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} best_time "$dir" "$rbin/rpict" -vf $name.vf $opts "$work/$name.oct")
    ratio=$(awk -v a="$t1" -v b="$tr" 'BEGIN { printf "%.2f", a / b }')
  fi
  printf '| %s | %s | %s | %s | %s |\n' "$name" "$t2" "$t1" "$tr" "$ratio"
done
echo "(best of $repeats runs, wall clock)"
