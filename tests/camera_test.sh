#!/bin/bash
# End-to-end tests of the camera options of tpict, apict and capict (issue
# 18, part 2): camera_test.sh CASE RENDER_BIN_DIR DATA_DIR GETINFO PCOMB PCOMPARE
#   resolution  the picture size and PIXASPECT of every case of
#               DATA_DIR/resolution/table.txt, made with real rpict (views of
#               every type, -x -y -pa, empty pictures)
#   dof         -pd: thread counts, the three renderers, -defaults, bad input
#   sequence    -S, -o and -pm: frames from standard input, files, motion blur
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
    # tpict for every entry, apict and capict for every third (their own
    # sampling has its own path through an empty or one-row picture).
    progs=("$TPICT")
    [ $((n % 3)) -eq 1 ] && progs+=("$APICT")
    [ $((n % 3)) -eq 2 ] && progs+=("$CAPICT")
    for prog in "${progs[@]}"; do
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
  [ "$n" -ge 270 ] || fail "only $n table entries read"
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
dof)
  # -pd: the same picture whatever the thread count; apict -ps 1 and capict
  # at every spacing 1 trace every cell's lens sample as tpict does.
  cp "$DATA/dof/dof.rad" "$DATA/dof/stripes.cal" .
  DOF="-vp 0 0 0 -vd 0 4 0 -vh 40 -vv 20 -x 90 -y 45 -ab 0 -av .05 .05 .05 -pd .3"
  # shellcheck disable=SC2086
  "$TPICT" $DOF -n 1 dof.rad | "$GETINFO" - > t1 || fail "tpict -pd -n 1"
  # shellcheck disable=SC2086
  "$TPICT" $DOF -n 2 dof.rad | "$GETINFO" - > t2 || fail "tpict -pd -n 2"
  cmp -s t1 t2 || fail "tpict -pd -n 1 and -n 2 differ"
  # shellcheck disable=SC2086
  "$APICT" $DOF -ps 1 dof.rad | "$GETINFO" - > a || fail "apict -pd"
  cmp -s t1 a || fail "apict -ps 1 -pd differs from tpict -pd"
  ones=$("$CAPICT" --help | awk '$1 ~ /^-p/ && $3 ~ /^-p/ { printf "%s 1 ", $1 }')
  # shellcheck disable=SC2086
  "$CAPICT" $DOF -ps 1 $ones dof.rad | "$GETINFO" - > c || fail "capict -pd"
  cmp -s t1 c || fail "capict -pd at every spacing 1 differs from tpict -pd"
  # shellcheck disable=SC2086
  "$APICT" $DOF -ps 4 -n 1 dof.rad | "$GETINFO" - > a1 || fail "apict -pd -ps 4 -n 1"
  # shellcheck disable=SC2086
  "$APICT" $DOF -ps 4 -n 2 dof.rad | "$GETINFO" - > a2 || fail "apict -pd -ps 4 -n 2"
  cmp -s a1 a2 || fail "apict -pd -n 1 and -n 2 differ"
  # shellcheck disable=SC2086
  "$CAPICT" $DOF -n 1 dof.rad | "$GETINFO" - > c1 || fail "capict -pd -n 1"
  # shellcheck disable=SC2086
  "$CAPICT" $DOF -n 2 dof.rad | "$GETINFO" - > c2 || fail "capict -pd -n 2"
  cmp -s c1 c2 || fail "capict -pd -n 1 and -n 2 differ"
  # -pd 0 is the pinhole picture, byte for byte.
  # shellcheck disable=SC2086
  "$TPICT" ${DOF%-pd .3} -pd 0 dof.rad | "$GETINFO" - > p0 || fail "tpict -pd 0"
  # shellcheck disable=SC2086
  "$TPICT" ${DOF%-pd .3} dof.rad | "$GETINFO" - > p || fail "tpict"
  cmp -s p0 p || fail "tpict -pd 0 differs from no -pd"
  cmp -s p t1 && fail "tpict -pd .3 is the pinhole picture"
  for prog in "$TPICT" "$APICT" "$CAPICT"; do
    "$prog" -pd .25 -defaults | grep -qxF -- "$(printf -- '-pd 0.250000\t\t\t# pixel depth-of-field')" ||
      fail "${prog##*/} -pd .25 -defaults"
  done
  "$TPICT" -pd x dof.rad > out 2> err
  [ $? -eq 1 ] && [ ! -s out ] && grep -q -- "-pd" err || fail "tpict -pd x: $(cat err)"
  ;;
sequence)
  # -S and -o: three views from standard input give three files, each the
  # picture a separate run with that view makes, with rpict's FRAME= line.
  cp "$DATA/dof/dof.rad" "$DATA/dof/stripes.cal" .
  BASE="-vp 0 0 0 -vd 0 4 0 -vh 40 -vv 20 -x 90 -y 45 -ab 0 -av .05 .05 .05"
  # View lines as rpict reads them (VIEW=, or rpict's or the renderer's own
  # command line); the others are skipped.
  printf '%s\n' "VIEW= -vp 0 0 0" "some other line" "rpict -vp .3 0 .1 -vd .1 4 0" "VIEW= -vp -.2 .5 0 -vh 30" > views
  for prog in "$TPICT" "$APICT" "$CAPICT"; do
    rm -f frame*.hdr
    # shellcheck disable=SC2086
    "$prog" $BASE -S 1 -o frame%d.hdr dof.rad < views > out 2> err || fail "${prog##*/} -S: $(cat err)"
    [ ! -s out ] || fail "${prog##*/} -S -o wrote to stdout"
    [ "$(ls frame*.hdr | wc -l)" -eq 3 ] || fail "${prog##*/} -S: $(ls frame*.hdr | tr '\n' ' ')"
    n=1
    for v in "-vp 0 0 0" "-vp .3 0 .1 -vd .1 4 0" "-vp -.2 .5 0 -vd .1 4 0 -vh 30"; do
      # shellcheck disable=SC2086
      "$prog" $BASE $v dof.rad | "$GETINFO" - > single || fail "${prog##*/} $v"
      "$GETINFO" - < frame$n.hdr > framed
      cmp -s single framed || fail "${prog##*/} frame $n differs from a separate run with $v"
      grep -aqx "FRAME=$n" frame$n.hdr || fail "${prog##*/} frame $n: no FRAME=$n line"
      n=$((n + 1))
    done
  done
  # Without -o the frames follow each other on standard output; from -S 5
  # they are numbered 5, 6, 7.
  # shellcheck disable=SC2086
  "$TPICT" $BASE -S 5 dof.rad < views > all.hdr || fail "tpict -S 5"
  [ "$(grep -ao '#?RADIANCE' all.hdr | wc -l)" -eq 3 ] || fail "tpict -S: not three pictures on stdout"
  [ "$(grep -a '^FRAME=' all.hdr | tr '\n' ' ')" = "FRAME=5 FRAME=6 FRAME=7 " ] || fail "tpict -S 5: frame numbers"
  # An existing frame's file is kept, as rpict keeps it.
  rm -f frame*.hdr
  echo keep > frame2.hdr
  # shellcheck disable=SC2086
  "$TPICT" $BASE -S 1 -o frame%d.hdr dof.rad < views 2> err || fail "tpict -S over an existing file: $(cat err)"
  [ "$(cat frame2.hdr)" = keep ] || fail "tpict -S clobbered frame2.hdr"
  [ -s frame1.hdr ] && [ -s frame3.hdr ] || fail "tpict -S skipped more than frame 2"
  # -pm: the second frame's rays are drawn from the first frame's view. A
  # sideways move blurs the vertical stripes; a move along them changes
  # next to nothing; no move at all is the picture without -pm, byte for byte.
  printf '%s\n' "VIEW= -vp 0 0 0" "VIEW= -vp .2 0 0" > across
  printf '%s\n' "VIEW= -vp 0 0 0" "VIEW= -vp 0 0 .03" > along
  printf '%s\n' "VIEW= -vp 0 0 0" "VIEW= -vp 0 0 0" > still
  for move in across along still; do
    rm -f m*.hdr
    # shellcheck disable=SC2086
    "$TPICT" $BASE -S 1 -o m%d.hdr dof.rad < $move || fail "tpict -S $move"
    mv m2.hdr plain_$move.hdr
    rm -f m*.hdr
    # shellcheck disable=SC2086
    "$TPICT" $BASE -pm 1 -S 1 -o m%d.hdr dof.rad < $move || fail "tpict -pm 1 -S $move"
    mv m2.hdr blur_$move.hdr
  done
  "$GETINFO" - < plain_still.hdr > ps
  "$GETINFO" - < blur_still.hdr > bs
  cmp -s ps bs || fail "-pm with a view that did not move differs from no -pm"
  across=$("$PCOMPARE" blur_across.hdr plain_across.hdr | head -1)
  along=$("$PCOMPARE" blur_along.hdr plain_along.hdr | head -1)
  echo "across: $across"
  echo "along: $along"
  w_across=$(echo "$across" | sed 's/.*within0.05=\([0-9.]*\).*/\1/')
  w_along=$(echo "$along" | sed 's/.*within0.05=\([0-9.]*\).*/\1/')
  awk -v a="$w_across" -v b="$w_along" 'BEGIN { exit !(a < .7 && b > .97) }' ||
    fail "-pm: within 5% of the unblurred frame: across $w_across (want < .7), along $w_along (want > .97)"
  # Bad input: a message, nothing written.
  "$TPICT" $BASE -S 1 < views > out 2> err
  [ $? -eq 1 ] && [ ! -s out ] && grep -q -- "-S" err || fail "tpict -S without a scene: $(cat err)"
  # shellcheck disable=SC2086
  "$TPICT" $BASE -o 'f%s.hdr' dof.rad > out 2> err
  [ $? -eq 1 ] && [ ! -s out ] && grep -q -- "-o" err || fail "tpict -o f%s.hdr: $(cat err)"
  # shellcheck disable=SC2086
  "$TPICT" $BASE -o frame2.hdr dof.rad > out 2> err
  [ $? -ne 0 ] && grep -q "cannot open output file" err || fail "tpict -o over an existing file: $(cat err)"
  [ "$(cat frame2.hdr)" = keep ] || fail "tpict -o clobbered frame2.hdr"
  for prog in "$TPICT" "$APICT" "$CAPICT"; do
    "$prog" -pm .5 -defaults | grep -qxF -- "$(printf -- '-pm 0.500000\t\t\t# pixel motion')" ||
      fail "${prog##*/} -pm .5 -defaults"
    "$prog" -S 2 -o x%d.hdr -defaults | grep -qE -- '^-(S|o)[[:space:]]' && fail "${prog##*/} -defaults lists -S or -o"
  done
  ;;
*)
  echo "unknown case $CASE"
  exit 2
  ;;
esac
[ "$FAILS" -eq 0 ] || { echo "$FAILS failure(s)"; exit 1; }
echo "pass"
