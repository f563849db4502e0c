#!/bin/sh
# rad_table_test.sh RAD DATA: our rad -n -e against real rad's on every
# combination of QUALITY, VARIABILITY, DETAIL, PENUMBRAS, INDIRECT, EXPOSURE
# and ZONE in DATA/table.txt.gz (made by DATA/make_table.sh; README.md
# there). With -r rpict our output must equal real rad's byte for byte; with
# our default renderer it must too once each command's leading "capict" is
# read as "rpict" (the only normalisation).
set -u
rad=$1 data=$2
. "$data/rif_entry.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$data/scene.rad" "$dir/"
gzip -dc "$data/table.txt.gz" > "$dir/want"
cd "$dir" || exit 1
# Our table, made as make_table.sh made real rad's, for each renderer.
sed -n 's/^=== //p' want > settings
: > rpict.txt
: > capict.txt
total=0
while IFS= read -r settings; do
  total=$((total + 1))
  write_rif "$settings" > t.rif
  echo "=== $settings" >> rpict.txt
  "$rad" -n -e -r rpict t.rif >> rpict.txt 2>> err.txt
  echo "=== $settings" >> capict.txt
  "$rad" -n -e t.rif >> capict.txt 2>> err.txt
done < settings
fails=0
[ "$total" -ge 1728 ] || { echo "FAIL only $total entries in the table"; fails=$((fails + 1)); }
[ -s err.txt ] && { echo "FAIL messages:"; head -n 5 err.txt; fails=$((fails + 1)); }
# An entry that differs shows as its === line and the lines that differ.
report() {  # report LABEL OURS
  if ! cmp -s want "$2"; then
    echo "FAIL $1: $(diff want "$2" | grep -c '^>') lines differ; the first entries:"
    diff want "$2" | head -n 12
    fails=$((fails + 1))
  fi
}
report "-r rpict" rpict.txt
sed 's/^\tcapict /\trpict /' capict.txt > capict_as_rpict.txt
report "capict (read as rpict)" capict_as_rpict.txt
echo "rad table: $total combinations compared twice, $fails failed"
[ "$fails" -eq 0 ]
