#!/usr/bin/env bash
# The cost of antimatter: one room, its far wall with two windows either
# cut by antimatter boxes (the view and shadow rays crossing them carry a
# clipping set and pass through the cut wall) or filled by plastic boxes of
# the same size. Prints tpict's rays per second on each (one thread) beside
# the plastic one, and tpict's time against real rpict's on the same scenes,
# side by side in one run.
# Usage: bench/antimatter_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
#   TPICT=path   another tpict        RES=n   the pictures' size (default 400)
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

scene() {  # scene HOLE_MATERIAL_LINE HOLE_MODIFIER
  cat <<RAD
void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .1 .1 .02 .05
void light lamp 0 0 3 20 20 20
void light sky 0 0 3 5 5 5
$1
!genbox wall room 4 4 3 -i
!genbox wall far 4 .2 3 | xform -t 0 4 0
sky polygon outside 0 0 12 0 4.6 0  4 4.6 0  4 4.6 3  0 4.6 3
!genbox $2 w1 1 .4 1.2 | xform -t .6 3.9 .8
!genbox $2 w2 1 .4 1.2 | xform -t 2.4 3.9 .8
red sphere ball 0 0 4 1.3 2 .6 .5
lamp polygon panel 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
RAD
}
scene 'void plastic infill 0 0 5 .3 .5 .3 0 0' infill > "$work/plastic.rad"
scene 'void antimatter hole 2 void wall 0 0' hole > "$work/antimatter.rad"
view="-vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x $res -y $res -ps 1 -pj 0 -dj 0 -ab 0 -t 1000"

# run_best CMD...: "seconds rays" of the fastest of $repeats runs (rays from -t's last report), in $work
run_best() {
  local best="" rays=""
  for ((i = 0; i < repeats; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    (cd "$work" && "$@" > /dev/null 2> err)
    t1=$(date +%s.%N)
    local n
    n=$(grep -o '[0-9]* rays' "$work/err" | tail -1 | cut -d' ' -f1)
    best=$(awk -v a="$t0" -v b="$t1" -v best="$best" 'BEGIN { d = b - a; if (best == "" || d < best) best = d; printf "%.3f", best }')
    rays=$n
  done
  echo "$best $rays"
}

printf '| scene | tpict (s) | tpict rays/s | vs plastic | rpict (s) | rpict rays/s | tpict/rpict time |\n|---|---|---|---|---|---|---|\n'
plastic_rate=""
for s in plastic antimatter; do
  # shellcheck disable=SC2086
  read -r tt tr < <(run_best "$tpict" -n 1 $view $s.rad)
  trate=$(awk -v r="$tr" -v t="$tt" 'BEGIN { printf "%.0f", r / t }')
  [[ -z $plastic_rate ]] && plastic_rate=$trate
  rt="-" rrate="-" ratio="-"
  if ((have_rpict)); then
    (cd "$work" && PATH="$rbin:$PATH" "$rbin/oconv" $s.rad > $s.oct)
    # shellcheck disable=SC2086
    read -r rt rr < <(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} run_best "$rbin/rpict" $view $s.oct)
    rrate=$(awk -v r="$rr" -v t="$rt" 'BEGIN { printf "%.0f", r / t }')
    ratio=$(awk -v a="$tt" -v b="$rt" 'BEGIN { printf "%.2f", a / b }')
  fi
  printf '| %s | %s | %s | %.2f | %s | %s | %s |\n' "$s" "$tt" "$trate" \
    "$(awk -v a="$trate" -v b="$plastic_rate" 'BEGIN { print a / b }')" "$rt" "$rrate" "$ratio"
done
echo "(best of $repeats runs, wall clock, one thread for tpict; rays as each program's -t report counts them)"
