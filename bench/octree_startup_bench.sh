#!/usr/bin/env bash
# Start-up of a big frozen octree (issue 15): bench/make_big_scene.py's
# scene of TRIANGLES triangles (default 1,000,000) frozen with real oconv -f,
# rendered as a 16x16 picture at -ab 0 by our tpict and real rpict side by
# side, so that reading the octree and building the acceleration structure
# are nearly all of the time. Best wall time of N runs, with that run's CPU
# time (user + system: on a loaded machine the fairer figure; tpict builds
# on all cores, rpict has one) and peak memory (max RSS); ratio = rpict /
# tpict (above 1: ours starts faster or smaller). Also our tpict on the .rad
# text, for the parser's share.
# Usage: bench/octree_startup_bench.sh [build-dir] [repeats]
#   (RADIANCE_BIN: real Radiance's bin, else from PATH; RADIANCE_LIB: its
#   lib, default BIN/../lib; TPICT: another tpict; TRIANGLES: scene size;
#   BASELINE_TPICT: a second tpict timed on the octree too, e.g. an older
#   build, for a before/after in the same run)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
repeats=${2:-3}
tpict=${TPICT:-$build/engine/programs/tpict}
radiance=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[[ -x $radiance/oconv && -x $radiance/rpict ]] || {
  echo "octree_startup_bench: needs Radiance's oconv and rpict (RADIANCE_BIN)" >&2
  exit 1
}
[[ -x $tpict ]] || { echo "octree_startup_bench: no tpict at $tpict (build first)" >&2; exit 1; }
triangles=${TRIANGLES:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

python3 "$here/bench/make_big_scene.py" big.rad --triangles "$triangles"
"$radiance/oconv" -f big.rad > big.oct
echo "scene: $triangles triangles; big.rad $(($(stat -c %s big.rad) / 1048576)) MB, frozen big.oct $(($(stat -c %s big.oct) / 1048576)) MB"

# The scene fills a 100 m cube; the view looks at it from one side.
view=(-vp -60 50 50 -vd 1 0 0 -vh 60 -vv 60 -x 16 -y 16 -ab 0)
rpict=(env "RAYPATH=.:${RADIANCE_LIB:-$radiance/../lib}" "$radiance/rpict")

# Best wall time of $repeats runs, that run's CPU time and peak RSS:
# "seconds cpu-seconds kilobytes".
best() {
  local best_wall="" best_cpu="" best_kb=""
  for ((i = 0; i < repeats; i++)); do
    /usr/bin/time -f '%e %U %S %M' -o time.txt "$@" > pic.hdr 2> err.txt || { cat err.txt >&2; exit 1; }
    read -r wall user sys kb < time.txt
    if [[ -z $best_wall ]] || awk -v a="$wall" -v b="$best_wall" 'BEGIN { exit !(a < b) }'; then
      best_wall=$wall
      best_cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')
      best_kb=$kb
    fi
  done
  echo "$best_wall $best_cpu $best_kb"
}

line() {  # label seconds cpu-seconds kilobytes
  printf '%-16s wall %6.2f s  cpu %6.2f s  peak %7.1f MB\n' "$1" "$2" "$3" "$(awk -v k="$4" 'BEGIN { print k / 1024 }')"
}

read -r rw rc rk <<< "$(best "${rpict[@]}" "${view[@]}" big.oct)"
line "rpict big.oct" "$rw" "$rc" "$rk"
read -r tw tc tk <<< "$(best "$tpict" "${view[@]}" big.oct)"
line "tpict big.oct" "$tw" "$tc" "$tk"
read -r sw sc sk <<< "$(best "$tpict" "${view[@]}" big.rad)"
line "tpict big.rad" "$sw" "$sc" "$sk"
if [[ -n ${BASELINE_TPICT:-} ]]; then
  read -r bw bc bk <<< "$(best "$BASELINE_TPICT" "${view[@]}" big.oct)"
  line "baseline big.oct" "$bw" "$bc" "$bk"
fi
printf 'ratio rpict / tpict on the octree: start-up wall %.2f, cpu %.2f, peak memory %.2f\n' \
  "$(awk -v a="$rw" -v b="$tw" 'BEGIN { print a / b }')" "$(awk -v a="$rc" -v b="$tc" 'BEGIN { print a / b }')" \
  "$(awk -v a="$rk" -v b="$tk" 'BEGIN { print a / b }')"
