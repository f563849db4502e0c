#!/usr/bin/env bash
# Times our oconv against Radiance's side by side (issue 15) on a scene of
# 300,000 triangles: a wavy tessellated surface (2 x 388 x 388 polygons, made
# here with awk), plain and frozen (-f). Best of N wall-clock seconds and the
# user CPU seconds of that run; ratio = theirs / ours (above 1: ours is
# faster). The two octrees are compared too: they must be the same bytes.
# Usage: bench/oconv_bench.sh [our-oconv] [radiance-oconv] [repeats]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
ours=${1:-$here/build/octree/programs/oconv}
theirs=${2:-${RADIANCE_BIN:+$RADIANCE_BIN/oconv}}
theirs=${theirs:-$(command -v oconv || true)}
repeats=${3:-3}
[[ -x $ours ]] || { echo "no oconv at $ours (build first)" >&2; exit 1; }
ours=$(cd "$(dirname "$ours")" && pwd)/$(basename "$ours")
[[ -n $theirs ]] && theirs=$(cd "$(dirname "$theirs")" && pwd)/$(basename "$theirs")
have_theirs=0
[[ -n $theirs && -x $theirs && $theirs != "$ours" ]] && have_theirs=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
awk 'BEGIN {
  n = 388
  print "void plastic grey 0 0 5 .5 .5 .5 0 0"
  for (i = 0; i < n; i++) for (j = 0; j < n; j++) {
    x0 = i / n * 10; x1 = (i + 1) / n * 10; y0 = j / n * 10; y1 = (j + 1) / n * 10
    z00 = sin(x0) * cos(y0); z10 = sin(x1) * cos(y0); z01 = sin(x0) * cos(y1); z11 = sin(x1) * cos(y1)
    printf "grey polygon t%d_%d_a\n0\n0\n9 %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", i, j, x0, y0, z00, x1, y0, z10, x1, y1, z11
    printf "grey polygon t%d_%d_b\n0\n0\n9 %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", i, j, x0, y0, z00, x1, y1, z11, x0, y1, z01
  }
}' > "$work/surface.rad"
echo "scene: $(grep -c polygon "$work/surface.rad") triangles"

# Best wall time of N runs, with that run's user CPU time: "wall user".
best_time() {
  local out_file=$1
  shift
  local best="" best_user=""
  for ((i = 0; i < repeats; i++)); do
    /usr/bin/time -o time.txt -f '%e %U' "$@" > "$out_file" 2> /dev/null
    read -r wall user < time.txt
    if [[ -z $best ]] || awk -v a="$wall" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$wall
      best_user=$user
    fi
  done
  echo "$best $best_user"
}

cd "$work"
printf '%-10s %18s %18s %8s %s\n' "case" "ours wall/user (s)" "radiance wall/user" "ratio" "octrees"
for case in plain frozen; do
  if [[ $case == plain ]]; then args=(surface.rad); else args=(-f surface.rad); fi
  read -r ow ou <<< "$(best_time ours.oct "$ours" "${args[@]}")"
  if ((have_theirs)); then
    read -r tw tu <<< "$(best_time theirs.oct "$theirs" "${args[@]}")"
    same=$(cmp -s ours.oct theirs.oct && echo equal || echo DIFFER)
    printf '%-10s %8s / %-7s %8s / %-7s %8s %s\n' "$case" "$ow" "$ou" "$tw" "$tu" \
      "$(awk -v a="$tw" -v b="$ow" 'BEGIN { printf "%.2f", a / b }')" "$same"
  else
    printf '%-10s %8s / %-7s %18s\n' "$case" "$ow" "$ou" "(no radiance oconv)"
  fi
done
