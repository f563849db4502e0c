#!/usr/bin/env bash
# Times capict's pfilt against Radiance's (when installed) on the same inputs.
# Usage: bench/pfilt_bench.sh [our-pfilt] [radiance-pfilt] [repeats]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
ours=${1:-$here/build/pfilt/pfilt}
# Radiance's pfilt: the second argument, else $RADIANCE_BIN/pfilt, else the one on PATH.
theirs=${2:-${RADIANCE_BIN:+$RADIANCE_BIN/pfilt}}
theirs=${theirs:-$(command -v pfilt || true)}
repeats=${3:-5}
input=${PFILT_BENCH_INPUT:-$here/../shared/reference/pfilt/in_cornell1536.hdr}

[[ -x $ours ]] || { echo "no pfilt at $ours (build first)" >&2; exit 1; }
[[ -f $input ]] || { echo "no input picture $input" >&2; exit 1; }
have_theirs=0
[[ -x $theirs ]] && have_theirs=1

# Best of N wall-clock seconds: the machine is shared, so the minimum is the
# least disturbed figure.
best_time() {
  local best=""
  for ((i = 0; i < repeats; i++)); do
    local t0 t1
    t0=$(date +%s.%N)
    "$@" > /dev/null
    t1=$(date +%s.%N)
    best=$(awk -v a="$t0" -v b="$t1" -v best="$best" \
      'BEGIN { d = b - a; if (best == "" || d < best) best = d; printf "%.4f", best }')
  done
  echo "$best"
}

printf '%-28s %10s %10s %8s\n' "options" "ours (s)" "radiance" "ratio"
for opts in "-1 -x /3 -y /3 -r .6" "-x /3 -y /3"; do
  # shellcheck disable=SC2086
  t_ours=$(best_time "$ours" $opts "$input")
  if ((have_theirs)); then
    # shellcheck disable=SC2086
    t_theirs=$(best_time "$theirs" $opts "$input")
    ratio=$(awk -v a="$t_ours" -v b="$t_theirs" 'BEGIN { printf "%.2f", a / b }')
  else
    t_theirs="-"
    ratio="-"
  fi
  printf '%-28s %10s %10s %8s\n' "$opts" "$t_ours" "$t_theirs" "$ratio"
done
echo "(best of $repeats runs; ratio = ours / radiance, below 1 is faster)"
