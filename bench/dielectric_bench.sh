#!/usr/bin/env bash
# The cost of dielectrics: the same room with a ball of plastic and with a
# ball of dielectric (and a glass of water: dielectric glass, interface
# between glass and water), rays per second for tpict on one thread beside
# plastic's, and tpict's time against real rpict's, side by side in one run.
# A dielectric traces two rays a hit (refracted, reflected) where plastic
# traces none at -ab 0, so pictures of it cost more rays; rays per second
# says what each ray costs.
# Usage: bench/dielectric_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
#   TPICT=path          another tpict (e.g. an older build's)
#   RES=n               the pictures' size (default 400: n x n)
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

room() {
  cat <<'RAD'
void plastic wall 0 0 5 .6 .6 .6 0 0
void light lamp 0 0 3 20 20 20
void plastic red 0 0 5 .7 .1 .1 .03 0
void dielectric crystal 0 0 5 .7 .85 .95 1.5 0
void dielectric glass 0 0 5 .85 .9 .88 1.5 0
void dielectric water 0 0 5 .6 .8 .9 1.33 0
void interface glasswater 0 0 8 .85 .9 .88 1.5 .6 .8 .9 1.33
!genbox wall room 4 4 3 -i
lamp polygon panel 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
RAD
}
{ room; echo "red sphere ball 0 0 4 2 2 .8 .7"; } > "$work/plastic.rad"
{ room; echo "crystal sphere ball 0 0 4 2 2 .8 .7"; } > "$work/dielectric.rad"
{
  room
  cat <<'RAD'
glass cylinder outer 0 0 7 2 2 .01 2 2 1.4 .5
glass ring bottom 0 0 8 2 2 .01 0 0 -1 0 .5
glass ring rim 0 0 8 2 2 1.4 0 0 1 .46 .5
glass tube inner 0 0 7 2 2 1 2 2 1.4 .46
glasswater tube wet 0 0 7 2 2 .06 2 2 1 .46
glasswater ring wetbottom 0 0 8 2 2 .06 0 0 1 0 .46
water ring surface 0 0 8 2 2 1 0 0 1 0 .46
red cylinder straw 0 0 7 1.9 1.9 .1 2.2 2.2 1.8 .02
RAD
} > "$work/water.rad"

# best_time CMD...: "seconds rays" of the fastest of $repeats runs, run in
# $work (the rays from the program's final -t report line on stderr).
best_time() {
  local best="" rays=""
  for ((i = 0; i < repeats; i++)); do
    local t0 t1 r
    t0=$(date +%s.%N)
    r=$(cd "$work" && "$1" -t 100000 "${@:2}" 2>&1 > /dev/null | sed -n 's/.*: \([0-9]*\) rays, 100.00%.*/\1/p' | tail -1)
    t1=$(date +%s.%N)
    read -r best rays < <(awk -v a="$t0" -v b="$t1" -v best="$best" -v r="$r" -v rays="$rays" \
      'BEGIN { d = b - a; if (best == "" || d < best) { best = d; rays = r } printf "%.3f %s\n", best, rays }')
  done
  echo "$best $rays"
}

view="-vp 2 .2 1.5 -vd 0 1 -.25 -vh 60 -vv 60 -x $res -y $res -ab 0 -av .05 .05 .05 -ps 1 -pj 0 -dj 0"
printf '| scene | tpict (s) | tpict rays | tpict Mrays/s | vs plastic | rpict (s) | rpict rays | rpict Mrays/s | tpict/rpict time |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
plastic_rate=""
for s in plastic dielectric water; do
  # shellcheck disable=SC2086
  read -r tt tr < <(best_time "$tpict" -n 1 $view $s.rad)
  trate=$(awk -v r="$tr" -v t="$tt" 'BEGIN { printf "%.3f", r / t / 1e6 }')
  [[ -z $plastic_rate ]] && plastic_rate=$trate
  rt="-" rr="-" rrate="-" ratio="-"
  if ((have_rpict)); then
    (cd "$work" && PATH="$rbin:$PATH" "$rbin/oconv" $s.rad > $s.oct)
    # shellcheck disable=SC2086
    read -r rt rr < <(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/../lib} best_time "$rbin/rpict" $view $s.oct)
    rrate=$(awk -v r="$rr" -v t="$rt" 'BEGIN { printf "%.3f", r / t / 1e6 }')
    ratio=$(awk -v a="$tt" -v b="$rt" 'BEGIN { printf "%.2f", a / b }')
  fi
  printf '| %s | %s | %s | %s | %.2f | %s | %s | %s | %s |\n' "$s" "$tt" "$tr" "$trate" \
    "$(awk -v a="$trate" -v b="$plastic_rate" 'BEGIN { print a / b }')" "$rt" "$rr" "$rrate" "$ratio"
done
echo "(best of $repeats runs, wall clock, one thread for tpict; rpict renders an octree made beforehand)"
