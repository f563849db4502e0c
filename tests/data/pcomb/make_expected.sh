#!/bin/sh
# Makes pcomb's test pictures and expected outputs with real Radiance (rpict,
# pfilt, ra_xyze and pcomb on PATH; RAYPATH with Radiance's lib for
# rayinit.cal). Run in this folder. See README.md.
set -e
oconv scene.rad > scene.oct
rpict -vp 0 -4 2 -vd 0 1 -.3 -vh 40 -vv 30 -x 16 -y 12 -ps 1 -pj 0 -dj 0 -ab 0 scene.oct > a.hdr
rpict -vtl -vp 0 0 5 -vd 0 0 -1 -vu 0 1 0 -vh 6 -vv 4.5 -x 16 -y 12 -ps 1 -pj 0 -dj 0 -ab 0 scene.oct > b.hdr
pfilt -1 -e 2 -p 1.25 b.hdr > e.hdr
pcomb -ff -e 'lo=li(1)' a.hdr > f.flt
pcomb -ff -e 'ro=ri(1);go=gi(1)*2;bo=bi(1)' b.hdr > f3.flt
ra_xyze a.hdr > x.hdr
rm -f scene.oct
mkdir -p expected
n=0
grep -v '^#' cases.txt | while IFS= read -r line; do
  n=$((n + 1))
  # shellcheck disable=SC2086
  eval "set -- $(printf '%s\n' "$line" | sed "s/[^ ][^ ]*/'&'/g")"
  pcomb "$@" > "expected/$n.out" 2> "expected/$n.err" || echo "status $?" >> "expected/$n.err"
done
