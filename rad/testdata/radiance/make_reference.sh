#!/usr/bin/env bash
# Computes the reference values in this folder with real Radiance (rtrace,
# -ab 0: a glow surface at z = 0 under a pattern, traced straight down, so
# that each ray's value is the pattern's value at the hit point). Run by hand
# where Radiance is installed; the tests read the *.out files it writes and
# never run Radiance. RADIANCE names the installation (bin/ and lib/).
set -euo pipefail
cd "$(dirname "$0")"
RADIANCE=${RADIANCE:-/work/radiance}
export PATH="$RADIANCE/bin:$PATH" RAYPATH=".:$RADIANCE/lib"
export LC_ALL=C
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# trace NAME POINTS: the scene on stdin modifies glow "g"; POINTS holds "x y"
# per line; NAME.out gets "x y r g b" per line, full float precision.
trace() {
  { cat; printf 'g polygon p 0 0 12 -1e13 -1e13 0  1e13 -1e13 0  1e13 1e13 0  -1e13 1e13 0\n'; } > "$tmp/scene.rad"
  oconv "$tmp/scene.rad" > "$tmp/scene.oct"
  awk '{print $1, $2, 1, 0, 0, -1}' "$2" |
    rtrace -h -ab 0 -w -fad "$tmp/scene.oct" |
    od -An -v -tf8 -w24 | awk '{printf "%.9g %.9g %.9g\n", $1, $2, $3}' > "$tmp/values"
  paste -d' ' "$2" "$tmp/values" > "$1.out"
}
# The same with only the red value kept ("x y v"), for the text cases.
trace_text() {
  trace "$@"
  awk '{print $1, $2, $3}' "$1.out" > "$tmp/text.out" && mv "$tmp/text.out" "$1.out"
}
glow() { printf '%s glow g 0 0 4 1 1 1 0\n' "$1"; }

# Query points: along a line, over a plane, over the text, and far away.
awk 'BEGIN { for (i = 0; i < 420; ++i) print -9 + i * 0.04373, 0.3;
             n = split("-50 50 -1000 1000 -1e6 1e6 -3 3", f, " "); for (k = 1; k <= n; ++k) print f[k], 0.3 }' > "$tmp/line"
awk 'BEGIN { for (y = -4.3; y < 6; y += 0.413) for (x = -5.2; x < 6; x += 0.371) print x, y;
             print 1e5, 2; print -2, -1e5; print 1e9, 1e9 }' > "$tmp/plane"
awk 'BEGIN { for (y = -0.31; y < 3.5; y += 0.0437) for (x = -0.52; x < 8.2; x += 0.0531) print x, y }' > "$tmp/text"
awk 'BEGIN { for (y = -0.3; y < 2.3; y += 0.0613) for (x = -0.3; x < 2.3; x += 0.0571) print x, y }' > "$tmp/unit"

# Data files through brightdata (the identity function on the value).
{ echo 'void brightdata d 4 ident even1.dat ident.cal cx 0 0'; glow d; } | trace data_even1 "$tmp/line"
{ echo 'void brightdata d 4 ident points1.dat ident.cal cx 0 0'; glow d; } | trace data_points1 "$tmp/line"
{ echo 'void brightdata d 5 ident mixed2.dat ident.cal cx cy 0 0'; glow d; } | trace data_mixed2 "$tmp/plane"
{ echo 'void brightdata d 6 ident grid3.dat ident.cal cx cy cz 0 0'; glow d; } | trace data_grid3 "$tmp/plane"

# Pictures as data through colorpict (u = x, v = y).
pcomb -x 7 -y 5 -e 'ro = x * .3 + .01; go = y * y * .2; bo = if(x - 3, 1, (x + y) * .05)' > pict_std.hdr
protate pict_std.hdr > pict_rot.hdr
getinfo -a 'PIXASPECT=0.6' < pict_std.hdr > pict_aspect.hdr
for p in std rot aspect; do
  { echo "void colorpict c 7 rf gf bf pict_$p.hdr ident.cal cx cy 0 0"; glow c; } | trace "pict_$p" "$tmp/unit"
done

# Text through brighttext (foreground 1, background 0).
{ echo 'void brighttext t 5 tiny.fnt . AIL -O. LxIA 0 11 0 3 0  1 0 0  0 -1 0  1 0'; glow t; } |
  trace_text text_inline "$tmp/text"
{ echo 'void brighttext t 2 tiny.fnt lines.txt 0 11 0 3 0  0.6 0 0  0 -1 0  1 0'; glow t; } |
  trace_text text_fixed "$tmp/text"
{ echo 'void brighttext t 2 tiny.fnt lines.txt 0 12 0 3 0  0.6 0 0  0 -1 0  1 0  0'; glow t; } |
  trace_text text_zero "$tmp/text"
{ echo 'void brighttext t 2 tiny.fnt lines.txt 0 12 0 3 0  0.6 0 0  0 -1 0  1 0  0.2'; glow t; } |
  trace_text text_proportional "$tmp/text"
{ echo 'void brighttext t 2 tiny.fnt lines.txt 0 12 0.2 3.1 0  0.45 0.12 0  0.15 -0.9 0  1 0  -0.15'; glow t; } |
  trace_text text_squeezed "$tmp/text"

# Spectra: each primitive's arguments, then the RGB it gives.
echo '0.5 0.5' > "$tmp/one"
: > spectra.out
while read -r args; do
  n=$(echo "$args" | wc -w)
  { echo "void spectrum s 0 0 $n $args"; glow s; } | trace "$tmp/spectrum" "$tmp/one"
  echo "spectrum $args : $(cut -d' ' -f3- "$tmp/spectrum.out")" >> spectra.out
done <<'LIST'
400 700 1 2 3 4 5
700 400 1 2 3 4 5
780 380 1 1 1
380 780 1 1 1 1
400 700 1 1 1
380 780 0.2 0.4 0.8 1 0.8 0.4 0.2 0.1 0.05
780 380 0.2 0.4 0.8 1 0.8 0.4 0.2 0.1 0.05
550 560 1 1 1
450 460 0 5 0 0
600 650 1 0 1 0 1 0
300 900 1 1 1 1 1 1 1 1 1 1 1 1 1
360 830 0 0 0 0 0 0 1 0 0 0 0 0 0 0 0 0
500 500.5 1 1 1 1 1
380 780 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1
620 700 3 2 1
700 620 3 2 1
420 480 0 1 0
LIST
for f in spectrum_even spectrum_down spectrum_points; do
  { echo "void specfile s 1 $f.dat 0 0"; glow s; } | trace "$tmp/specfile" "$tmp/one"
  echo "specfile $f.dat : $(cut -d' ' -f3- "$tmp/specfile.out")" >> spectra.out
done
awk 'BEGIN { for (x = -0.5; x <= 1.51; x += 0.0625) print x, 0.5 }' > "$tmp/xs"
{ echo 'void specdata s 4 sf specdata2.dat ident.cal cx 0 0'; glow s; } | trace specdata "$tmp/xs"

# Hyperspectral pictures (Radiance_spectra) made by rtrace -co from a specfunc
# of our own (hsr.cal) on a glow, seen by a parallel view of the unit square.
hsr() {  # NAME XRES YRES RTRACE-SPECTRAL-OPTIONS...
  local name=$1 x=$2 y=$3
  shift 3
  printf 'void specfunc s 2 hsr hsr.cal 0 2 380 780\ns glow g 0 0 4 1 1 1 0\n' > "$tmp/hsr.rad"
  printf 'g polygon p 0 0 12 -1e3 -1e3 0  1e3 -1e3 0  1e3 1e3 0  -1e3 1e3 0\n' >> "$tmp/hsr.rad"
  (cd "$tmp" && oconv -f hsr.rad > hsr.oct)
  vwrays -ff -pa 0 -x "$x" -y "$y" -vtl -vp .5 .5 1 -vd 0 0 -1 -vu 0 1 0 -vh 1 -vv 1 |
    rtrace -ffc -co "$@" -x "$x" -y "$y" -ab 0 "$tmp/hsr.oct" > "$name.hsr"
}
hsr spec_std 7 5 -cs 8
hsr spec_narrow 6 4 -cs 5 -cw 420 680
hsr spec_tall 4 6 -cs 24
getinfo -a 'PIXASPECT=0.6' < spec_tall.hsr > "$tmp/tall.hsr" && mv "$tmp/tall.hsr" spec_tall.hsr

# trace_bands NAME POINTS N OPTIONS...: as trace, with rtrace -co and its
# spectral options, so that NAME.out gets "x y s1 .. sN" (the N samples).
trace_bands() {
  local name=$1 points=$2 n=$3
  shift 3
  { cat; printf 'g polygon p 0 0 12 -1e13 -1e13 0  1e13 -1e13 0  1e13 1e13 0  -1e13 1e13 0\n'; } > "$tmp/scene.rad"
  oconv "$tmp/scene.rad" > "$tmp/scene.oct"
  awk '{print $1, $2, 1, 0, 0, -1}' "$points" |
    rtrace -h -ab 0 -w -fad -co "$@" "$tmp/scene.oct" |
    od -An -v -tf8 -w$((8 * n)) | awk '{s = sprintf("%.9g", $1); for (i = 2; i <= NF; ++i) s = s sprintf(" %.9g", $i); print s}' > "$tmp/values"
  paste -d' ' "$points" "$tmp/values" > "$name.out"
}
awk 'BEGIN { for (y = -0.3; y < 2.3; y += 0.173) for (x = -0.3; x < 2.3; x += 0.163) print x, y }' > "$tmp/coarse"

# specpict of each: RGB at three components (the identity function; for
# spec_narrow one weighting each sample by its wavelength), and the samples
# themselves at the picture's own spectral sampling.
{ echo 'void specpict s 5 sf spec_std.hsr ident.cal cx cy 0 0'; glow s; } | trace spec_std "$tmp/unit"
{ echo 'void specpict s 5 sw spec_narrow.hsr ident.cal cx cy 0 0'; glow s; } | trace spec_narrow "$tmp/unit"
{ echo 'void specpict s 5 sf spec_tall.hsr ident.cal cx cy 0 0'; glow s; } | trace spec_tall "$tmp/unit"
{ echo 'void specpict s 5 sf spec_std.hsr ident.cal cx cy 0 0'; glow s; } | trace_bands spec_std_bands "$tmp/coarse" 8 -cs 8
{ echo 'void specpict s 5 sf spec_narrow.hsr ident.cal cx cy 0 0'; glow s; } |
  trace_bands spec_narrow_bands "$tmp/coarse" 5 -cs 5 -cw 420 680
{ echo 'void specpict s 5 sf spec_tall.hsr ident.cal cx cy 0 0'; glow s; } | trace_bands spec_tall_bands "$tmp/coarse" 24 -cs 24
