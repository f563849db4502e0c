#!/bin/bash
# End-to-end tests of octrees and inline commands as the renderers' scene
# arguments: octree_input_test.sh CASE RENDER_BIN_DIR GETINFO DATA_DIR XFORM
# The octrees in DATA_DIR (tests/data/octree) were made by real oconv from
# the .rad files beside them (README.md there). Exit 0 = pass.
set -u
CASE=$1 BIN=$2 GETINFO=$3 DATA=$4 XFORM=$5
WORK=$(mktemp -d "${TMPDIR:-/tmp}/capict_octree.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
cp "$DATA"/*.rad "$DATA"/*.oct . || exit 2
FAILS=0
fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }

VIEW="-vp 2 .25 1.5 -vd 0 1 -.125 -vh 70 -vv 55 -x 48 -y 36 -ps 1 -pj 0"

# pixels OUT PROGRAM ARGS...: the picture's pixels (header dropped) into OUT.
pixels() {
  local out=$1; shift
  "$@" 2> err.txt | "$GETINFO" - > "$out" || fail "'$*' failed: $(cat err.txt)"
  [ -s "$out" ] || fail "'$*' wrote no picture: $(cat err.txt)"
}

# expect_fail_with STATUS TEXT CMD...: exit STATUS (1 bad input, 2 a file
# that cannot be opened), TEXT in stderr, no output.
expect_fail_with() {
  local want=$1 text=$2; shift 2
  "$@" > out 2> err
  local got=$?
  [ "$got" -eq "$want" ] || fail "'$*' exited $got, expected $want"
  grep -qF -- "$text" err || fail "'$*': stderr '$(cat err)' lacks '$text'"
  [ ! -s out ] || fail "'$*' wrote $(stat -c %s out) bytes to stdout"
}

case $CASE in
identity)
  # The octree's picture is the .rad files' picture, byte for byte: direct
  # only, and one ambient bounce without the irradiance cache (which alone
  # depends on the cube: case cube).
  for prog in tpict capict apict; do
    for amb in "-ab 0" "-ab 1 -aa 0 -ad 32 -as 0"; do
      # shellcheck disable=SC2086
      pixels rad.px "$BIN/$prog" $VIEW $amb mat.rad geom.rad
      # shellcheck disable=SC2086
      pixels oct.px "$BIN/$prog" $VIEW $amb files.oct
      cmp -s rad.px oct.px || fail "$prog $amb: files.oct differs from mat.rad geom.rad"
      # shellcheck disable=SC2086
      pixels frozen.px "$BIN/$prog" $VIEW $amb frozen.oct
      cmp -s rad.px frozen.px || fail "$prog $amb: frozen.oct differs from mat.rad geom.rad"
    done
  done
  # Detected by content, not by name.
  cp frozen.oct scene.rad
  # shellcheck disable=SC2086
  pixels named.px "$BIN/tpict" $VIEW -ab 0 scene.rad
  # shellcheck disable=SC2086
  pixels rad.px "$BIN/tpict" $VIEW -ab 0 mat.rad geom.rad
  cmp -s rad.px named.px || fail "an octree named scene.rad was not read as an octree"
  ;;
cube)
  # With the irradiance cache, -ar's radii and the cache's cube come from the
  # octree's cube: big.oct (oconv -b -8 -8 -8 16) renders as the .rad files
  # plus corners.rad, two unseen triangles that make the bounds that cube,
  # and not as the .rad files alone (bounds 4 wide).
  AMB="-ab 1 -aa .2 -ar 16 -ad 64 -as 0 -n 1"  # one thread: the cache fills in one order
  for prog in tpict capict; do
    # shellcheck disable=SC2086
    pixels big.px "$BIN/$prog" $VIEW $AMB big.oct
    # shellcheck disable=SC2086
    pixels corners.px "$BIN/$prog" $VIEW $AMB mat.rad geom.rad corners.rad
    # shellcheck disable=SC2086
    pixels plain.px "$BIN/$prog" $VIEW $AMB mat.rad geom.rad
    cmp -s big.px corners.px || fail "$prog: big.oct differs from the .rad files with the same bounds"
    cmp -s big.px plain.px && fail "$prog: big.oct renders as if its cube were ignored"
  done
  ;;
header)
  # rpict's header on an octree: the octree's lines (FORMAT= dropped) come
  # first, then the command line without the octree.
  # shellcheck disable=SC2086
  "$BIN/tpict" $VIEW files.oct > p.hdr 2> err.txt || fail "tpict files.oct: $(cat err.txt)"
  "$GETINFO" < p.hdr > h
  [ "$(sed -n 1p h)" = "#?RADIANCE" ] || fail "first line: $(sed -n 1p h)"
  [ "$(sed -n 2p h)" = "oconv mat.rad geom.rad" ] || fail "octree header line: $(sed -n 2p h)"
  [ "$(sed -n 3p h)" = "tpict $VIEW" ] || fail "command line: $(sed -n 3p h)"
  [ "$(head -c 11 p.hdr)" = "#?RADIANCE" ] || fail "the picture does not start with #?RADIANCE"
  [ "$(grep -c FORMAT= h)" -eq 1 ] || fail "FORMAT lines: $(grep FORMAT= h)"
  grep -q "FORMAT=32-bit_rle_rgbe" h || fail "picture FORMAT: $(cat h)"
  [ "$(grep -c RADIANCE h)" -eq 1 ] || fail "#?RADIANCE lines: $(cat h)"
  ;;
errors)
  # A truncated octree, garbage after an octree header, a recorded file
  # missing, a recorded file changed, an octree mixed with other arguments.
  head -c 300 files.oct > cut.oct
  expect_fail_with 1 "cut.oct: truncated octree" "$BIN/tpict" $VIEW cut.oct
  { printf '#?RADIANCE\nFORMAT=Radiance_octree\n\n'; head -c 200 /dev/urandom | tr -d '\001'; } > garbage.oct
  expect_fail_with 1 "garbage.oct: incompatible octree format" "$BIN/tpict" $VIEW garbage.oct
  mkdir away && cp files.oct away/ && cp geom.rad away/
  cd away && expect_fail_with 2 "files.oct: recorded scene file mat.rad: cannot open" "$BIN/tpict" $VIEW files.oct; cd ..
  mkdir changed && cp files.oct mat.rad changed/ && { cat geom.rad; echo "white sphere extra 0 0 4 1 1 1 .1"; } > changed/geom.rad
  cd changed && expect_fail_with 1 "files.oct: bad object count (" "$BIN/capict" $VIEW files.oct; cd ..
  grep -qF "octree stale?" changed/err || fail "stale octree message: $(cat changed/err)"
  # Same count, but where the tree has the ball there is now a material.
  mkdir swapped && cp files.oct mat.rad swapped/ && sed 's/^paint sphere ball 0 0 4 /void plastic ball 0 0 5 .5 /' geom.rad > swapped/geom.rad
  cd swapped && expect_fail_with 1 "files.oct: modifier in tree (plastic 'ball' at geom.rad:" "$BIN/tpict" $VIEW files.oct; cd ..
  expect_fail_with 1 "files.oct: an octree must be the only scene argument" "$BIN/tpict" $VIEW files.oct mat.rad
  expect_fail_with 1 "frozen.oct: an octree must be the only scene argument" "$BIN/apict" $VIEW mat.rad frozen.oct
  expect_fail_with 1 "truncated octree" "$BIN/capict" $VIEW cut.oct
  ;;
instances)
  # The octrees instances name are read and checked as the scene argument is
  # (one loader): a missing, truncated or corrupt octree, a recorded file
  # missing or changed, each named with the instance.
  printf 'void instance piece 1 files.oct\n0\n0\n' > inst.rad
  printf 'void instance piece 1 frozen.oct\n0\n0\n' > instf.rad
  # shellcheck disable=SC2086
  pixels inst.px "$BIN/tpict" $VIEW -ab 0 inst.rad
  # shellcheck disable=SC2086
  pixels instf.px "$BIN/tpict" $VIEW -ab 0 instf.rad
  cmp -s inst.px instf.px || fail "an instance of files.oct differs from one of frozen.oct"
  printf 'void instance lost 1 none.oct\n0\n0\n' > lost.rad
  expect_fail_with 2 "lost.rad:1: instance 'lost': cannot find octree file \"none.oct\"" "$BIN/tpict" $VIEW lost.rad
  head -c 300 files.oct > cut.oct
  printf 'void instance piece 1 cut.oct\n0\n0\n' > cut.rad
  expect_fail_with 1 "cut.rad:1: instance 'piece': " "$BIN/tpict" $VIEW cut.rad
  grep -qF "cut.oct: truncated octree" err || fail "truncated instance octree: $(cat err)"
  { printf '#?RADIANCE\nFORMAT=Radiance_octree\n\n'; head -c 200 /dev/urandom | tr -d '\001'; } > garbage.oct
  printf 'void instance piece 1 garbage.oct\n0\n0\n' > garbage.rad
  expect_fail_with 1 "garbage.rad:1: instance 'piece': " "$BIN/capict" $VIEW garbage.rad
  grep -qF "garbage.oct: incompatible octree format" err || fail "corrupt instance octree: $(cat err)"
  mkdir away && cp files.oct geom.rad inst.rad away/
  cd away && expect_fail_with 2 "inst.rad:1: instance 'piece': " "$BIN/tpict" $VIEW inst.rad; cd ..
  grep -qF "files.oct: recorded scene file mat.rad: cannot open" away/err || fail "missing recorded file: $(cat away/err)"
  mkdir changed && cp files.oct mat.rad inst.rad changed/ && { cat geom.rad; echo "white sphere extra 0 0 4 1 1 1 .1"; } > changed/geom.rad
  cd changed && expect_fail_with 1 "inst.rad:1: instance 'piece': " "$BIN/apict" $VIEW inst.rad; cd ..
  grep -qF "files.oct: bad object count (" changed/err || fail "changed recorded file: $(cat changed/err)"
  grep -qF "octree stale?" changed/err || fail "stale instance octree message: $(cat changed/err)"
  mkdir swapped && cp files.oct mat.rad inst.rad swapped/ && sed 's/^paint sphere ball 0 0 4 /void plastic ball 0 0 5 .5 /' geom.rad > swapped/geom.rad
  cd swapped && expect_fail_with 1 "inst.rad:1: instance 'piece': " "$BIN/tpict" $VIEW inst.rad; cd ..
  grep -qF "files.oct: modifier in tree (plastic 'ball' at geom.rad:" swapped/err || fail "swapped recorded file: $(cat swapped/err)"
  ;;
stdin)
  # Given no scene argument, as rpict: the octree on standard input, from a
  # file or a pipe; the picture is the file argument's, byte for byte.
  for prog in tpict capict apict; do
    for oct in files.oct frozen.oct; do
      # shellcheck disable=SC2086
      "$BIN/$prog" $VIEW $oct > arg.hdr 2> err.txt || fail "$prog $oct: $(cat err.txt)"
      # shellcheck disable=SC2086
      "$BIN/$prog" $VIEW < $oct > in.hdr 2> err.txt || fail "$prog < $oct: $(cat err.txt)"
      # shellcheck disable=SC2086
      cat $oct | "$BIN/$prog" $VIEW > pipe.hdr 2> err.txt || fail "cat $oct | $prog: $(cat err.txt)"
      [ -s arg.hdr ] || fail "$prog $oct wrote nothing"
      # Byte for byte but for the time of the run (CAPDATE=, GMT=).
      for f in arg in pipe; do sed -i '/^CAPDATE=/d;/^GMT=/d' $f.hdr; done
      cmp -s arg.hdr in.hdr || fail "$prog < $oct differs from $prog $oct"
      cmp -s arg.hdr pipe.hdr || fail "cat $oct | $prog differs from $prog $oct"
    done
    # shellcheck disable=SC2086
    expect_fail_with 1 "$prog: standard input: not an octree" "$BIN/$prog" $VIEW < mat.rad
    # shellcheck disable=SC2086
    expect_fail_with 1 "$prog: standard input: not an octree (nothing to read)" "$BIN/$prog" $VIEW < /dev/null
    head -c 300 files.oct > cut.oct
    # shellcheck disable=SC2086
    expect_fail_with 1 "$prog: standard input: truncated octree" "$BIN/$prog" $VIEW < cut.oct
    # A terminal is not read from (script gives the program one).
    if command -v script > /dev/null; then
      script -qec "'$BIN/$prog' $VIEW > tty.out 2> tty.err; echo \$? > tty.rc" /dev/null < /dev/null > /dev/null 2>&1
      [ "$(cat tty.rc 2>/dev/null)" = 1 ] || fail "$prog on a terminal exited $(cat tty.rc 2>/dev/null)"
      grep -qF "standard input is a terminal" tty.err || fail "$prog on a terminal: $(cat tty.err)"
      [ ! -s tty.out ] || fail "$prog on a terminal wrote a picture"
    fi
  done
  ;;
commands)
  # '!' arguments are commands whose output is scene text, as oconv takes
  # them: in-process xform, a shell command, and a command writing an octree.
  # shellcheck disable=SC2086
  pixels plain.px "$BIN/tpict" $VIEW mat.rad geom.rad
  # shellcheck disable=SC2086
  pixels xf0.px "$BIN/tpict" $VIEW mat.rad '!xform -rz 0 geom.rad'
  cmp -s plain.px xf0.px || fail "'!xform -rz 0 geom.rad' differs from geom.rad"
  # shellcheck disable=SC2086
  pixels cat.px "$BIN/tpict" $VIEW '!cat mat.rad' geom.rad
  cmp -s plain.px cat.px || fail "'!cat mat.rad' differs from mat.rad"
  "$XFORM" -t .25 0 0 geom.rad > moved.rad 2> err.txt || fail "xform: $(cat err.txt)"
  # shellcheck disable=SC2086
  pixels moved.px "$BIN/tpict" $VIEW mat.rad moved.rad
  # shellcheck disable=SC2086
  pixels inline.px "$BIN/capict" $VIEW mat.rad '!xform -t .25 0 0 geom.rad'
  # shellcheck disable=SC2086
  pixels movedc.px "$BIN/capict" $VIEW mat.rad moved.rad
  cmp -s movedc.px inline.px || fail "capict '!xform -t .25 0 0 geom.rad' differs from its output as a file"
  cmp -s moved.px plain.px && fail "the moved scene renders as the unmoved one"
  # rpict's "!command" octree argument: an octree on the command's output.
  # shellcheck disable=SC2086
  pixels catoct.px "$BIN/tpict" $VIEW '!cat files.oct'
  cmp -s plain.px catoct.px || fail "'!cat files.oct' differs from files.oct"
  expect_fail_with 2 "!xform -rz 30 nothere.rad: " "$BIN/tpict" $VIEW mat.rad '!xform -rz 30 nothere.rad'
  expect_fail_with 1 "!false" "$BIN/tpict" $VIEW mat.rad '!false'
  ;;
*)
  echo "unknown case $CASE"
  exit 2
  ;;
esac
[ "$FAILS" -eq 0 ]
