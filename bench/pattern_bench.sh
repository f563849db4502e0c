#!/usr/bin/env bash
# The cost of function patterns: the same room with plain walls and with
# walls that carry a colorfunc of about ten operations (issue 14's target:
# at most 1.2x the plain time), timed for tpict on one thread and, side by
# side, for real rpict (its own ratio for comparison).
# Usage: bench/pattern_bench.sh [repeats]   (RADIANCE_BIN=dir with rpict/oconv, or PATH)
#   TPICT=path          another tpict (e.g. an older build's)
#   RES=n               the pictures' size (default 512: n x n)
#   CALLGRIND=1         also count instructions (valgrind --tool=callgrind, one
#                       run of each at 96x96: repeatable where wall time is not)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-3}
tpict=$(realpath "${TPICT:-$here/build/engine/programs/tpict}")
res=${RES:-512}
rbin=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[[ -x $tpict ]] || { echo "build tpict first ($tpict)" >&2; exit 1; }
have_rpict=0
[[ -x $rbin/rpict && -x $rbin/oconv ]] && have_rpict=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# About ten operations per colour channel (the three share `wave`).
cat > "$work/walls.cal" <<'CAL'
wave = .55 + .3 * sin(Px * 7.1) * cos(Py * 3.3) + .1 * Pz;
wr = wave * .9;
wg = wave * .8;
wb = wave * .7;
CAL
scene() {  # scene WALL_MODIFIER
  cat <<RAD
void colorfunc pattern 4 wr wg wb walls.cal
0
0
$1 plastic wall 0 0 5 .8 .8 .8 0 0
void plastic red 0 0 5 .7 .1 .1 0 0
void light lamp 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
red sphere ball 0 0 4 1.3 2 .6 .5
lamp polygon panel 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
RAD
}
scene void > "$work/plain.rad"
scene pattern > "$work/pattern.rad"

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

view="-vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x $res -y $res -ps 1 -pj 0 -dj 0"
printf '| -ab | tpict plain (s) | tpict colorfunc (s) | ratio | rpict plain (s) | rpict colorfunc (s) | ratio |\n|---|---|---|---|---|---|---|\n'
for ab in 0 1; do
  # shellcheck disable=SC2086
  tp=$(best_time "$tpict" -n 1 $view -ab $ab plain.rad)
  # shellcheck disable=SC2086
  tc=$(best_time "$tpict" -n 1 $view -ab $ab pattern.rad)
  rp="-" rc="-" rr="-"
  if ((have_rpict)); then
    for s in plain pattern; do
      (cd "$work" && PATH="$rbin:$PATH" "$rbin/oconv" $s.rad > $s.oct)
    done
    # shellcheck disable=SC2086
    rp=$(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} best_time "$rbin/rpict" $view -ab $ab plain.oct)
    # shellcheck disable=SC2086
    rc=$(PATH="$rbin:$PATH" RAYPATH=${RAYPATH:-.:$rbin/lib} best_time "$rbin/rpict" $view -ab $ab pattern.oct)
    rr=$(awk -v a="$rc" -v b="$rp" 'BEGIN { printf "%.2f", a / b }')
  fi
  printf '| %s | %s | %s | %.2f | %s | %s | %s |\n' "$ab" "$tp" "$tc" "$(awk -v a="$tc" -v b="$tp" 'BEGIN { print a / b }')" \
    "$rp" "$rc" "$rr"
done
echo "(best of $repeats runs, wall clock, one thread for tpict)"

if [[ ${CALLGRIND:-0} == 1 ]]; then
  command -v valgrind > /dev/null || { echo "CALLGRIND=1: valgrind not found" >&2; exit 1; }
  small="-vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x 96 -y 96 -ps 1 -pj 0 -dj 0"
  instructions() {  # instructions CMD...: the instructions callgrind counts, run in $work
    (cd "$work" && valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 > /dev/null) |
      sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  }
  printf '\n| -ab | tpict plain (instructions) | tpict colorfunc (instructions) | ratio |\n|---|---|---|---|\n'
  for ab in 0 1; do
    # shellcheck disable=SC2086
    ip=$(instructions "$tpict" -n 1 $small -ab $ab plain.rad)
    # shellcheck disable=SC2086
    ic=$(instructions "$tpict" -n 1 $small -ab $ab pattern.rad)
    printf '| %s | %s | %s | %.3f |\n' "$ab" "$ip" "$ic" "$(awk -v a="$ic" -v b="$ip" 'BEGIN { print a / b }')"
  done
  echo "(valgrind --tool=callgrind, 96x96, one thread)"
fi
