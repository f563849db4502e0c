#!/bin/bash
# End-to-end tests of the camera options of tpict, apict and capict (issue
# 18, part 2): camera_test.sh CASE RENDER_BIN_DIR DATA_DIR GETINFO PCOMB PCOMPARE
#   resolution  the picture size and PIXASPECT of every case of
#               DATA_DIR/resolution/table.txt, made with real rpict
#   irradiance  -i: a furnace check against the closed form, apict -ps 1 and
#               capict at every spacing 1 equal to tpict, -defaults, bad input
# Each case runs in a fresh temporary directory. Exit 0 = pass.
set -u
CASE=$1 BIN=$2 DATA=$3 GETINFO=$4 PCOMB=$5 PCOMPARE=$6
TPICT=$BIN/tpict APICT=$BIN/apict CAPICT=$BIN/capict
WORK=$(mktemp -d "${TMPDIR:-/tmp}/capict_camera.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
FAILS=0
fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }

# The resolution line and PIXASPECT of a picture, as make_table.sh prints them.
size_of() {
  local line pa
  line=$(grep -a -m1 -E '^[-+][XY] +[0-9]+ [-+][XY] +[0-9]+$' "$1" | tr -s ' ')
  pa=$(grep -a -m1 '^PIXASPECT=' "$1" | sed 's/PIXASPECT= *//')
  echo "$line ${pa:-1}"
}

case $CASE in
resolution)
  cp "$DATA/resolution/scene.rad" .
  n=0
  while IFS= read -r entry; do
    opts=${entry% => *} want=${entry#* => }
    for prog in "$TPICT" "$CAPICT"; do
      # shellcheck disable=SC2086
      if ! "$prog" -vp 0 0 0 -vd 0 1 0 $opts -ab 0 -ps 1 -w scene.rad > pic.hdr 2> err; then
        got="error: $(cat err)"
      else
        got=$(size_of pic.hdr)
      fi
      [ "$got" = "$want" ] || fail "${prog##*/} $opts: '$got', rpict '$want'"
    done
    n=$((n + 1))
  done < "$DATA/resolution/table.txt"
  [ "$n" -gt 500 ] || fail "only $n table entries read"
  ;;
irradiance)
  # Furnace: a floor of plastic, metal and mirror under a sun 60 degrees up
  # (radiance 1000, 0.5 degrees across). Under -i every point of it shows
  # the irradiance L omega cos(30 degrees), whatever its material.
  cat > floor.rad <<'SCENE'
void light sunl 0 0 3 1000 1000 1000
sunl source sun 0 0 4 0 -1 1.7320508 .5
void plastic p 0 0 5 .3 .3 .3 .05 .02
void metal m 0 0 5 .8 .7 .6 .9 0
void mirror mi 0 0 3 .9 .9 .9
p polygon f1 0 0 12 -2 -2 0  0 -2 0  0 0 0  -2 0 0
m polygon f2 0 0 12 0 -2 0  2 -2 0  2 0 0  0 0 0
mi polygon f3 0 0 12 -2 0 0  0 0 0  0 2 0  -2 2 0
p polygon f4 0 0 12 0 0 0  2 0 0  2 2 0  0 2 0
SCENE
  TOP="-vtl -vp 0 0 5 -vd 0 0 -1 -vu 0 1 0 -vh 3.8 -vv 3.8 -x 16 -y 16"
  e=$(awk 'BEGIN { pi = atan2(0, -1); print 1000 * 2 * pi * (1 - cos(.25 * pi / 180)) * sqrt(3) / 2 }')
  "$PCOMB" -x 16 -y 16 -e "ro=$e;go=$e;bo=$e" > exact.hdr || fail "pcomb"
  for prog in "$TPICT" "$APICT" "$CAPICT"; do
    # shellcheck disable=SC2086
    "$prog" $TOP -i -ab 0 floor.rad > furnace.hdr 2> err || fail "${prog##*/} -i: $(cat err)"
    "$PCOMPARE" -max .001 furnace.hdr exact.hdr > cmp || fail "${prog##*/} -i: not the irradiance $e: $(cat cmp)"
    # shellcheck disable=SC2086
    "$prog" $TOP -ab 0 floor.rad > plain.hdr 2> err || fail "${prog##*/}: $(cat err)"
    "$PCOMPARE" -max .5 plain.hdr exact.hdr > /dev/null && fail "${prog##*/} without -i shows the irradiance"
  done
  # The room of the conformance test: apict -ps 1 and capict with every
  # spacing 1 trace every cell, and equal tpict byte for byte under -i too.
  cp "$DATA/irradiance/irradiance.rad" .
  ROOM="-vp 0 -3.8 2 -vd 0 1 -.25 -vh 80 -vv 70 -x 60 -y 50 -i -ab 0 -av .02 .02 .02"
  # shellcheck disable=SC2086
  "$TPICT" $ROOM irradiance.rad | "$GETINFO" - > t || fail "tpict room"
  # shellcheck disable=SC2086
  "$APICT" $ROOM -ps 1 irradiance.rad | "$GETINFO" - > a || fail "apict room"
  cmp -s t a || fail "apict -ps 1 -i differs from tpict -i"
  ones=$("$CAPICT" --help | awk '$1 ~ /^-p/ && $3 ~ /^-p/ { printf "%s 1 ", $1 }')
  [ -n "$ones" ] || fail "no component spacings in capict --help"
  # shellcheck disable=SC2086
  "$CAPICT" $ROOM -ps 1 $ones irradiance.rad | "$GETINFO" - > c || fail "capict room"
  cmp -s t c || fail "capict -i at every spacing 1 differs from tpict -i"
  # The same with the irradiance cache off (-aa 0) and one bounce.
  # shellcheck disable=SC2086
  "$TPICT" $ROOM -ab 1 -aa 0 -ad 16 irradiance.rad | "$GETINFO" - > t1 || fail "tpict room -ab 1"
  # shellcheck disable=SC2086
  "$CAPICT" $ROOM -ab 1 -aa 0 -ad 16 -ps 1 $ones irradiance.rad | "$GETINFO" - > c1 || fail "capict room -ab 1"
  cmp -s t1 c1 || fail "capict -i -ab 1 -aa 0 at every spacing 1 differs from tpict"
  # -defaults: rpict's lines.
  for prog in "$TPICT" "$APICT" "$CAPICT"; do
    "$prog" -defaults | grep -qxF -- "$(printf -- '-i-\t\t\t\t# irradiance calculation off')" ||
      fail "${prog##*/} -defaults: no -i- line"
    "$prog" -i -defaults | grep -qxF -- "$(printf -- '-i+\t\t\t\t# irradiance calculation on')" ||
      fail "${prog##*/} -i -defaults: no -i+ line"
  done
  # Bad input: a message, status 1, nothing on stdout.
  "$TPICT" -iq floor.rad > out 2> err
  [ $? -eq 1 ] && [ ! -s out ] && grep -q -- "-iq" err || fail "tpict -iq: $(cat err)"
  ;;
*)
  echo "unknown case $CASE"
  exit 2
  ;;
esac
[ "$FAILS" -eq 0 ] || { echo "$FAILS failure(s)"; exit 1; }
echo "pass"
