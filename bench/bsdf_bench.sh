#!/usr/bin/env bash
# BSDF windows (issue 16): tests/data/bsdf/window.rad (a room lit through a
# clear-ish Klems pane and a diffusing panel) and tests/data/tensor/trees.rad
# (the same room through tensor-tree windows: a TensorTree3 frosted pane, a
# TensorTree4 lenticular panel, a Lambertian tree) rendered by tpict on one thread
# and, side by side in the same run, by real rpict, at -ab 0 and -ab 1, with
# the rpict/tpict time ratio; and the cost of the material itself: the same
# rooms with the windows turned into plastic of about their reflectance, for
# both renderers (BSDF time over plastic time).
# Usage: bench/bsdf_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH;
#   RADIANCE_LIB=Radiance's library, default RADIANCE_BIN/../lib)
#   TPICT=path   another tpict;  RES=n   the pictures' size (default 400)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
tpict=$(realpath "${TPICT:-$here/build/engine/programs/tpict}")
res=${RES:-400}
rbin=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[[ -x $tpict ]] || { echo "build tpict first ($tpict)" >&2; exit 1; }
have_rpict=0
[[ -x $rbin/rpict && -x $rbin/oconv ]] && have_rpict=1
rpath=.:${RADIANCE_LIB:-$rbin/../lib}  # rpict needs its rayinit.cal
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here"/tests/data/bsdf/{window.rad,window.vf,clear_glazing.xml,diffusing.xml} "$work/"
# The same room, the two windows plastic instead.
sed -e 's/^void BSDF clear_pane .*/void plastic clear_pane 0 0 5 .1 .1 .1 0 0/' \
    -e 's/^void BSDF diffusing_panel .*/void plastic diffusing_panel 0 0 5 .3 .3 .3 0 0/' \
    "$work/window.rad" > "$work/plastic.rad"
cp "$here"/tests/data/tensor/{trees.rad,frosted_tt3.xml,aniso_tt4.xml,lambert_tt3.xml} "$work/"
sed -e 's/^void BSDF frosted_pane .*/void plastic frosted_pane 0 0 5 .1 .1 .1 0 0/' \
    -e 's/^void BSDF lenticular_panel .*/void plastic lenticular_panel 0 0 5 .1 .1 .1 0 0/' \
    -e 's/^void BSDF lambert_panel .*/void plastic lambert_panel 0 0 5 .5 .5 .5 0 0/' \
    "$work/trees.rad" > "$work/trees_plastic.rad"
scenes=(window plastic trees trees_plastic)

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
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "-" || b == "-" || b == 0) print "-"; else printf "%.2f", a / b }'; }

view="-vf window.vf -x $res -y $res -ps 1 -pj 0 -dj 0"
if ((have_rpict)); then
  for s in "${scenes[@]}"; do (cd "$work" && PATH="$rbin:$PATH" RAYPATH="$rpath" "$rbin/oconv" $s.rad > $s.oct); done
fi
printf '| -ab | scene | tpict (s) | rpict (s) | rpict / tpict |\n|---|---|---|---|---|\n'
declare -A t r
for ab in 0 1; do
  for s in "${scenes[@]}"; do
    # shellcheck disable=SC2086
    t[$ab$s]=$(best_time env -u RAYPATH "$tpict" -n 1 $view -ab $ab $s.rad)
    r[$ab$s]="-"
    # shellcheck disable=SC2086
    if ((have_rpict)); then
      # shellcheck disable=SC2086
      (cd "$work" && RAYPATH="$rpath" "$rbin/rpict" $view -x 8 -y 8 -ab $ab $s.oct > /dev/null) ||
        { echo "rpict fails on $s.rad" >&2; exit 1; }
      # shellcheck disable=SC2086
      r[$ab$s]=$(best_time env RAYPATH="$rpath" "$rbin/rpict" $view -ab $ab $s.oct)
    fi
    printf '| %s | %s | %s | %s | %s |\n' "$ab" "$s" "${t[$ab$s]}" "${r[$ab$s]}" "$(ratio "${r[$ab$s]}" "${t[$ab$s]}")"
  done
done
printf '\n| -ab | windows | tpict BSDF / plastic | rpict BSDF / plastic |\n|---|---|---|---|\n'
for ab in 0 1; do
  for pair in "window plastic Klems" "trees trees_plastic tensor-tree"; do
    read -r b p name <<< "$pair"
    printf '| %s | %s | %s | %s |\n' "$ab" "$name" "$(ratio "${t[$ab$b]}" "${t[$ab$p]}")" \
      "$(ratio "${r[$ab$b]}" "${r[$ab$p]}")"
  done
done
