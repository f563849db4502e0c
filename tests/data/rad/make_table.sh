#!/bin/sh
# make_table.sh RAD_BIN_DIR [OUT]: runs real Radiance's `rad -n -e` on one
# .rif per combination of QUALITY (L M H), VARIABILITY (L M H), DETAIL
# (L M H), PENUMBRAS (T F), INDIRECT (0..3), EXPOSURE (none, +1, -2.5, .5)
# and ZONE (interior, exterior), over scene.rad, and writes the table
# (default: table.txt.gz beside this script, gzip -9 -n). Each entry is a line
# "=== " + the combination's settings, then rad's output (the variables and
# the commands, the TAB before each command kept). The test
# (tests/rad_table_test.sh) writes the same .rif from that line (write_rif,
# rif_entry.sh) and compares our rad's output with the entry.
set -eu
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
. "$here/rif_entry.sh"
out=${2:-$here/table.txt.gz}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$here/scene.rad" "$dir/"
: > "$out.tmp"
for qual in L M H; do
for var in L M H; do
for det in L M H; do
for pen in T F; do
for ind in 0 1 2 3; do
for exp in none +1 -2.5 .5; do
for zone in "I 0 6 0 4 0 3" "E -4 10 -6 10 0 5"; do
  settings="QUAL=$qual VAR=$var DET=$det PEN=$pen IND=$ind EXP=$exp ZONE=$zone"
  write_rif "$settings" > "$dir/t.rif"
  echo "=== $settings" >> "$out.tmp"
  (cd "$dir" && PATH="$bin:$PATH" rad -n -e t.rif) >> "$out.tmp"
done; done; done; done; done; done; done
gzip -9 -n -c "$out.tmp" > "$out"
rm -f "$out.tmp"
