#!/usr/bin/env bash
# Times our pcomb against Radiance's (when installed) side by side on a
# 4096x4096 picture with a ten-operation expression (issue 14), and the plain
# sum of inputs. Best of N wall-clock seconds and the user CPU seconds of
# that run; ratio = ours / theirs (below 1: ours is faster).
# Usage: bench/pcomb_bench.sh [our-pcomb] [radiance-pcomb] [repeats]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
ours=${1:-$here/build/pcomb/pcomb}
theirs=${2:-${RADIANCE_BIN:+$RADIANCE_BIN/pcomb}}
theirs=${theirs:-$(command -v pcomb || true)}
repeats=${3:-3}
[[ -x $ours ]] || { echo "no pcomb at $ours (build first)" >&2; exit 1; }
have_theirs=0
[[ -n $theirs && -x $theirs ]] && have_theirs=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The input: a smooth colourful 4096x4096 picture, made by our pcomb.
"$ours" -x 4096 -y 4096 -e 'ro=.5+.4*sin(x/300);go=.5+.4*cos(y/250);bo=(x+y)/8192' > "$work/in.hdr"

# Best wall time of N runs, with that run's user CPU time: "wall user".
best_time() {
  local best="" best_user=""
  for ((i = 0; i < repeats; i++)); do
    local out
    out=$( { /usr/bin/time -f '%e %U' "$@" > /dev/null; } 2>&1 | tail -n 1)
    read -r wall user <<< "$out"
    if [[ -z $best ]] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall
      best_user=$user
    fi
  done
  echo "$best $best_user"
}

expr='ro=ri(1)*1.2+gi(1)*.1-bi(1)*.05+.01;go=gi(1)*1.1+ri(1)*.2-.01;bo=sqrt(bi(1)*bi(1)+.001)*.9'
printf '%-22s %18s %18s %8s\n' "case" "ours wall/user (s)" "radiance wall/user" "ratio"
for case in expression sum; do
  if [[ $case == expression ]]; then args=(-e "$expr" "$work/in.hdr"); else args=("$work/in.hdr" "$work/in.hdr"); fi
  read -r w_ours u_ours <<< "$(best_time "$ours" "${args[@]}")"
  if ((have_theirs)); then
    read -r w_theirs u_theirs <<< "$(best_time "$theirs" "${args[@]}")"
    ratio=$(awk -v a="$w_ours" -v b="$w_theirs" 'BEGIN { printf "%.2f", a / b }')
    printf '%-22s %9s / %-6s %9s / %-6s %8s\n' "$case" "$w_ours" "$u_ours" "$w_theirs" "$u_theirs" "$ratio"
  else
    printf '%-22s %9s / %-6s %18s %8s\n' "$case" "$w_ours" "$u_ours" "(no pcomb)" "-"
  fi
done
