#!/usr/bin/env bash
# Writes table.txt: the picture size and pixel aspect real rpict gives for
# each view and -x -y -pa of the cases below (rpict and oconv on PATH).
# A line: the options, then "=>", then rpict's resolution line (-Y N +X M)
# and its PIXASPECT= value ("1" when rpict writes none).
# Usage: ./make_table.sh > table.txt
set -euo pipefail
cd "$(dirname "$0")"
oct=$(mktemp /tmp/resolution.XXXXXX.oct)
pic=$(mktemp /tmp/resolution.XXXXXX.hdr)
trap 'rm -f "$oct" "$pic" "$pic.err"' EXIT
oconv scene.rad > "$oct"
views=(
  "-vtv -vh 45 -vv 45" "-vtv -vh 60 -vv 40" "-vtv -vh 30 -vv 90" "-vtv -vh 170 -vv 10" "-vtl -vh 4 -vv 3"
  "-vth -vh 180 -vv 180" "-vta -vh 90 -vv 150" "-vts -vh 180 -vv 120" "-vtc -vh 360 -vv 90"
)
sizes=("-x 64 -y 64" "-x 100 -y 37" "-x 37 -y 100" "-x 1 -y 64" "-x 200 -y 1" "-x 3 -y 2")
# PIXASPECT= is written only outside .995..1.005.
aspects=("" "-pa 0" "-pa .5" "-pa 2" "-pa 1.004")
for v in "${views[@]}"; do
  for s in "${sizes[@]}"; do
    for a in "${aspects[@]}"; do
      opts="$v $s $a"
      # shellcheck disable=SC2086
      if ! rpict -vp 0 0 0 -vd 0 1 0 $opts -ab 0 -ps 1 "$oct" > "$pic" 2> "$pic.err"; then
        echo "$opts => error"
        continue
      fi
      pa=$(grep -a -m1 '^PIXASPECT=' "$pic" | sed 's/PIXASPECT= *//' || true)
      line=$(grep -a -m1 -E '^[-+][XY] +[0-9]+ [-+][XY] +[0-9]+$' "$pic" | tr -s ' ')
      echo "$opts => $line ${pa:-1}"
    done
  done
done
