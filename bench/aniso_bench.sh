#!/usr/bin/env bash
# The anisotropic materials' cost (issue 16): one room whose floor and ball
# are, in turn, plastic, plastic2, metal, metal2, trans, trans2, ashik2 and
# WGMDfunc (given plastic2's lobe; the anisotropic ones oriented by a
# function file, each beside its isotropic relative with the mean of its
# roughnesses), rendered direct only
# (-ab 0, their rough specular rays traced). For each: tpict's rays per
# second on one thread and its time relative to plastic's, and, side by
# side, real rpict's time and rpict/tpict. (The two count rays differently:
# rays per second are compared within tpict only.)
# Usage: bench/aniso_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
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

cat > "$work/brush.cal" <<'CAL'
circ_x = -Py;
circ_y = Px;
circ_z = 0;
CAL
declare -A material=(
  [plastic]="void plastic m 0 0 5 .5 .4 .3 .2 .1"
  [plastic2]="void plastic2 m 4 circ_x circ_y circ_z brush.cal 0 6 .5 .4 .3 .2 .05 .15"
  [metal]="void metal m 0 0 5 .8 .7 .6 .9 .1"
  [metal2]="void metal2 m 4 circ_x circ_y circ_z brush.cal 0 6 .8 .7 .6 .9 .05 .15"
  [trans]="void trans m 0 0 7 .6 .7 .5 .2 .1 .6 .5"
  [trans2]="void trans2 m 4 circ_x circ_y circ_z brush.cal 0 8 .6 .7 .5 .2 .05 .15 .6 .5"
  [ashik2]="void ashik2 m 4 circ_x circ_y circ_z brush.cal 0 8 .3 .25 .2 .4 .4 .4 400 40"
  [WGMDfunc]="void WGMDfunc m 13 void .2 .05 .15 void 0 0 0 void circ_x circ_y circ_z brush.cal 0 9 .4 .32 .24 0 0 0 0 0 0"
)
order=(plastic plastic2 metal metal2 trans trans2 ashik2 WGMDfunc)
for name in "${order[@]}"; do
  cat > "$work/$name.rad" <<RAD
void light lamp 0 0 3 30 30 30
lamp sphere bulb 0 0 4 2 2.6 2.4 .12
void plastic wall 0 0 5 .7 .7 .7 0 0
!genbox wall room 4 4 3 -i
${material[$name]}
m polygon plate 0 0 12 .3 .8 .02  3.7 .8 .02  3.7 3.7 .02  .3 3.7 .02
m sphere ball 0 0 4 2 2.6 .6 .55
RAD
done

view="-vp 2 .2 1.8 -vd 0 1 -.35 -vh 75 -vv 65 -x $res -y $res -ab 0 -ps 1 -pj 0 -dj 0"
best=""  # set by run: best wall seconds; rays: the rays its report gave
run() {  # run CMD...: $repeats runs in $work
  best=""
  for ((i = 0; i < repeats; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    (cd "$work" && "$@" > /dev/null 2> err)
    t1=$(date +%s.%N)
    best=$(awk -v a="$t0" -v b="$t1" -v best="$best" \
      'BEGIN { d = b - a; if (best == "" || d < best) best = d; printf "%.3f", best }')
  done
  rays=$(grep -o '[0-9]* rays' "$work/err" | tail -1 | cut -d' ' -f1 || true)
}

printf '| material | tpict (s) | tpict rays/s | time / plastic | rpict (s) | rpict / plastic | rpict / tpict |\n|---|---|---|---|---|---|---|\n'
plastic_t="" plastic_r=""
for name in "${order[@]}"; do
  # shellcheck disable=SC2086
  run "$tpict" -n 1 -t 100000 $view "$name.rad"
  t=$best
  rate=$(awk -v n="$rays" -v t="$t" 'BEGIN { printf "%.0f", n / t }')
  [[ -z $plastic_t ]] && plastic_t=$t
  r="-" rr="-" ratio="-"
  if ((have_rpict)); then
    (cd "$work" && PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} "$rbin/oconv" "$name.rad" > "$name.oct")
    # shellcheck disable=SC2086
    PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/../lib:$rbin/lib} run "$rbin/rpict" $view "$name.oct"
    r=$best
    [[ -z $plastic_r ]] && plastic_r=$r
    rr=$(awk -v a="$r" -v b="$plastic_r" 'BEGIN { printf "%.2f", a / b }')
    ratio=$(awk -v a="$r" -v b="$t" 'BEGIN { printf "%.2f", a / b }')
  fi
  printf '| %s | %s | %s | %.2f | %s | %s | %s |\n' "$name" "$t" "$rate" \
    "$(awk -v a="$t" -v b="$plastic_t" 'BEGIN { print a / b }')" "$r" "$rr" "$ratio"
done
echo "(best of $repeats runs, wall clock, one thread for tpict, ${res}x${res})"
