#!/bin/bash
# The instance benchmark of issue 15: a 100,000-triangle object (a wavy
# sheet, generated here), frozen with oconv -f, placed 1000 times by
# `instance`. Side by side with real rpict (from $RADIANCE_BIN or PATH):
# peak memory (max RSS) and start-up (a 1x1 picture: reading, building and
# one ray) of the thousand-instance scene, and the time of a picture.
# Then our tpict's rays per second (one thread, 2048x1536, start-up taken
# off) on instanced geometry against the same geometry flattened (COPIES
# copies, default 10: flattening all 1000 would be 100 million triangles).
# Usage: bench/instance_bench.sh [build-dir]   (default: build; TPICT= another tpict)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$here/build}" && pwd)
tpict=${TPICT:-$build/engine/programs/tpict}
radiance=${RADIANCE_BIN:-$(dirname "$(command -v rpict 2>/dev/null || echo /nonexistent/rpict)")}
[ -x "$radiance/oconv" ] || { echo "instance_bench: needs Radiance's oconv (RADIANCE_BIN)" >&2; exit 1; }
copies=${COPIES:-10}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$out"

# 250 x 200 cells, two triangles each: 100,000 triangles.
awk 'BEGIN {
  print "void plastic paint 0 0 5 .6 .5 .4 .02 .05"
  nx = 250; ny = 200; n = 0
  for (i = 0; i < nx; i++) for (j = 0; j < ny; j++) {
    x0 = i / nx; x1 = (i + 1) / nx; y0 = j / ny; y1 = (j + 1) / ny
    z00 = .08 * sin(9 * x0) * cos(7 * y0); z10 = .08 * sin(9 * x1) * cos(7 * y0)
    z01 = .08 * sin(9 * x0) * cos(7 * y1); z11 = .08 * sin(9 * x1) * cos(7 * y1)
    printf "paint polygon t%d 0 0 9 %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", n++, x0, y0, z00, x1, y0, z10, x1, y1, z11
    printf "paint polygon t%d 0 0 9 %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", n++, x0, y0, z00, x1, y1, z11, x0, y1, z01
  }
}' > sheet.rad
"$radiance/oconv" -f sheet.rad > sheet.oct

lights='void light sun 0 0 3 1e4 1e4 1e4
sun source s 0 0 4 .3 -.5 1 3
void light sky 0 0 3 .5 .5 .6
sky source dome 0 0 4 0 0 1 180
'
# 1000 placements on a 40 x 25 grid, each turned and scaled a little.
{
  printf '%s' "$lights"
  awk 'BEGIN { for (k = 0; k < 1000; k++)
    printf "void instance i%d 9 sheet.oct -rz %d -s %.3f -t %.1f %.1f 0\n0\n0\n", k, (k * 37) % 360, .8 + (k % 7) * .05, 1.5 * (k % 40), 1.5 * int(k / 40) }'
} > thousand.rad
# The first $copies placements, as instances and flattened.
{ printf '%s' "$lights"; head -n $((3 * copies)) <(tail -n +5 thousand.rad); } > some.rad
{
  printf '%s' "$lights"
  for k in $(seq 0 $((copies - 1))); do
    args=$(sed -n "$((5 + 3 * k))p" thousand.rad | cut -d' ' -f6-)
    "$radiance/xform" $args sheet.rad
  done
} > some_flat.rad

view_all="-vp 30 -25 30 -vd 0 1 -1 -vh 60 -vv 45"
view_some="-vp 7 -6 6 -vd 0 1 -1.1 -vh 50 -vv 40"
render="-ab 0 -ps 1 -pj 0 -dj 0"

measure() {  # label command...
  local label=$1; shift
  /usr/bin/time -f "%e %M" -o time "$@" > pic.hdr 2> err || { cat err >&2; exit 1; }
  read -r wall kb < time
  printf '%-44s wall %7.2f s  peak %8.1f MB\n' "$label" "$wall" "$(echo "$kb / 1024" | bc -l)"
  echo "$wall $kb" > last
}

echo "# thousand instances of a 100,000-triangle frozen octree"
"$radiance/oconv" thousand.rad > thousand.oct
rpict="env RAYPATH=.:${RADIANCE_LIB:-$radiance/../lib} $radiance/rpict"  # rayinit.cal from Radiance's library
measure "rpict start-up (1x1)" $rpict $view_all $render -x 1 -y 1 thousand.oct
read -r r_start r_kb < last
measure "tpict start-up (1x1)" "$tpict" $view_all $render -x 1 -y 1 thousand.rad
read -r t_start t_kb < last
measure "rpict 512x384" $rpict $view_all $render -x 512 -y 384 thousand.oct
read -r r_pic r_pkb < last
measure "tpict 512x384 (-n 1)" "$tpict" $view_all $render -x 512 -y 384 -n 1 thousand.rad
read -r t_pic t_pkb < last
printf 'ratios rpict/tpict: start-up %.2f, peak at start-up %.2f, picture time %.2f, peak %.2f\n' \
  "$(echo "$r_start / $t_start" | bc -l)" "$(echo "$r_kb / $t_kb" | bc -l)" \
  "$(echo "$r_pic / $t_pic" | bc -l)" "$(echo "$r_pkb / $t_pkb" | bc -l)"

echo "# tpict: $copies placements as instances against the same $copies copies flattened"
rays() {  # label scene: rays per second of the picture, its start-up (a 1x1 run) taken off
  /usr/bin/time -f "%e" -o time "$tpict" $view_some $render -x 1 -y 1 -n 1 -t 100000 "$2" > pic.hdr 2> err
  read -r start < time
  local n0
  n0=$(grep -o '[0-9]* rays' err | tail -1 | cut -d' ' -f1)
  /usr/bin/time -f "%e %M" -o time "$tpict" $view_some $render -x 2048 -y 1536 -n 1 -t 100000 "$2" > pic.hdr 2> err
  read -r wall kb < time
  local n
  n=$(( $(grep -o '[0-9]* rays' err | tail -1 | cut -d' ' -f1) - n0 ))
  printf '%-44s wall %7.2f s (start-up %5.2f s)  peak %8.1f MB  %s rays  %.0f rays/s\n' "$1" "$wall" "$start" \
    "$(echo "$kb / 1024" | bc -l)" "$n" "$(echo "$n / ($wall - $start)" | bc -l)"
  echo "$n $(echo "$wall - $start" | bc -l)" > last
}
rays "tpict instanced ($copies)" some.rad
read -r ni wi < last
rays "tpict flattened ($copies x 100,000 triangles)" some_flat.rad
read -r nf wf < last
printf 'rays/s instanced / flattened: %.2f\n' "$(echo "($ni / $wi) / ($nf / $wf)" | bc -l)"
