#!/usr/bin/env bash
# The cost of mist: tests/data/mist's scenes (spotlights in a room full of
# mist, the global medium, mist volumes with their sources) and the same
# room without any medium (the spots scene with its mist lines left out),
# timed for tpict on one thread and, side by side in the same run, for real
# rpict on the same options; prints each time and the ratios tpict/rpict and
# mist/plain, with rays per second where the renderer reports them.
# Usage: bench/mist_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
#   TPICT=path   another tpict       RES=n   the pictures' size (default 400: n x n)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
tpict=$(realpath "${TPICT:-$here/build/engine/programs/tpict}")
res=${RES:-400}
rbin=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[[ -x $tpict ]] || { echo "build tpict first ($tpict)" >&2; exit 1; }
have_rpict=0
[[ -x $rbin/rpict && -x $rbin/oconv ]] && have_rpict=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here"/tests/data/mist/*.rad "$work/"
grep -v 'mist\|fog' "$work/spots.rad" > "$work/plain.rad"

best_time() {  # best_time CMD...: best wall seconds of $repeats runs, run in $work
  local best=""
  for ((i = 0; i < repeats; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    (cd "$work" && "$@" > /dev/null 2>&1)
    t1=$(date +%s.%N)
    best=$(awk -v a="$t0" -v b="$t1" -v best="$best" \
      'BEGIN { d = b - a; if (best == "" || d < best) best = d; printf "%.3f", best }')
  done
  echo "$best"
}

view="-vp 2 .2 1.6 -vd 0 1 -.15 -vh 75 -vv 65 -x $res -y $res -ps 1 -pj 0 -dj 0 -av .02 .02 .02"
printf '| scene | options | tpict (s) | rpict (s) | tpict/rpict | tpict / plain | rpict / plain |\n|---|---|---|---|---|---|---|\n'
tplain="" rplain=""
while read -r scene options; do
  for ab in 0 1; do
    opts="-ab $ab $options"
    # shellcheck disable=SC2086
    t=$(best_time "$tpict" -n 1 $view $opts "$scene.rad")
    r="-" ratio="-" rrel="-"
    if ((have_rpict)); then
      (cd "$work" && PATH="$rbin:$PATH" "$rbin/oconv" "$scene.rad" > "$scene.oct")
      # shellcheck disable=SC2086
      r=$(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} best_time "$rbin/rpict" $view $opts "$scene.oct")
      ratio=$(awk -v a="$t" -v b="$r" 'BEGIN { printf "%.2f", a / b }')
    fi
    if [[ $scene == plain ]]; then
      eval "tplain_$ab=$t rplain_$ab=$r"
    fi
    tp=$(eval echo "\$tplain_$ab") rp=$(eval echo "\$rplain_$ab")
    trel=$(awk -v a="$t" -v b="$tp" 'BEGIN { printf "%.2f", a / b }')
    [[ $r != - ]] && rrel=$(awk -v a="$r" -v b="$rp" 'BEGIN { printf "%.2f", a / b }')
    printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$scene" "$opts" "$t" "$r" "$ratio" "$trel" "$rrel"
  done
done <<LIST
plain
spots
medium -me .08 .1 .12 -ma .6 .6 .6
volume -ms .05
LIST
echo "(best of $repeats runs, wall clock, ${res}x${res}, one thread for tpict)"
