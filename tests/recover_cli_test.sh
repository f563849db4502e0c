#!/bin/bash
# End-to-end tests of -z, -e, -r/-ro and interrupted renders:
#   recover_cli_test.sh CASE RENDER_BIN_DIR GETINFO_PATH DEPTH_DATA_DIR
# Each case runs in a fresh temporary directory. Exit 0 = pass.
set -u
CASE=$1 BIN=$2 GETINFO=$3 DATA=$4
TPICT=$BIN/tpict APICT=$BIN/apict CAPICT=$BIN/capict
WORK=$(mktemp -d "${TMPDIR:-/tmp}/capict_recover.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 2
FAILS=0
fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }

# A box room lit by a light panel, a plastic sphere and a metal block.
cat > room.rad <<'SCENE'
void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .1 .1 .02 .05
void metal steel 0 0 5 .8 .8 .8 .9 .1
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
red sphere ball 0 0 4 1.3 2 .6 .5
steel polygon plate 0 0 12 2.5 1.5 .01  3.5 1.5 .01  3.5 2.5 .01  2.5 2.5 .01
SCENE
VIEW="-vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55"
export PATH=$BIN:$PATH

# pixels FILE: the picture's bytes after its header (resolution line and
# scanlines), which the dates in the header do not touch.
pixels() { "$GETINFO" - < "$1"; }

# running_until_bigger FILE BYTES PID: waits (up to 120 s) until FILE holds
# more than BYTES; false if the process ended first.
running_until_bigger() {
  local i
  for ((i = 0; i < 1200; i++)); do
    [ "$(stat -c %s "$1" 2> /dev/null || echo 0)" -gt "$2" ] && return 0
    kill -0 "$3" 2> /dev/null || return 1
    sleep 0.1
  done
  return 1
}

# busy_for PID TICKS: waits (up to 120 s) until the process has used TICKS
# clock ticks (1/100 s) of CPU time; false if it ended first.
busy_for() {
  local i t
  for ((i = 0; i < 2400; i++)); do
    t=$(awk '{ print $14 + $15 }' "/proc/$1/stat" 2> /dev/null) || return 1
    [ -n "$t" ] || return 1
    [ "$t" -ge "$2" ] && return 0
    sleep 0.05
  done
  return 1
}

case $CASE in
depth)
  # rpict's -z values at -ab 0 -ps 1 -pj 0 (tests/data/depth/README.md):
  # the distance along each ray, 1e10 for the sky and for nothing.
  DV="-vp 0 -4 1.2 -vd 0 1 -.05 -vh 80 -vv 60 -x 40 -y 30 -ab 0 -pj 0 -dj 0"
  # shellcheck disable=SC2086
  "$TPICT" $DV -w- -z t.z "$DATA/depth.rad" > t.hdr 2> err || fail "tpict -z: $(cat err)"
  # Byte for byte: the same floats.
  cmp -s t.z "$DATA/rpict.z" || fail "tpict -z differs from rpict's"
  # -z changes nothing in the picture.
  # shellcheck disable=SC2086
  "$TPICT" $DV -w- "$DATA/depth.rad" > t0.hdr || fail "tpict without -z"
  cmp -s <(pixels t.hdr) <(pixels t0.hdr) || fail "-z changed tpict's picture"
  # The adaptive renderers: the first surface along every cell's ray, also
  # where the picture is interpolated (-ps 4), the same values here.
  for p in "$APICT -ps 1" "$APICT -ps 4" "$CAPICT -ps 4"; do
    # shellcheck disable=SC2086
    $p $DV -w- -z a.z "$DATA/depth.rad" > a.hdr 2> err || fail "$p -z: $(cat err)"
    cmp -s a.z t.z || fail "$p -z differs from tpict's"
  done
  # An older, larger z file is cut to the picture's size.
  head -c 10000 /dev/zero > big.z
  # shellcheck disable=SC2086
  "$TPICT" $DV -w- -z big.z "$DATA/depth.rad" > /dev/null || fail "tpict -z over a larger file"
  cmp -s big.z t.z || fail "a larger z file was not replaced"
  # No -defaults line for -z, -e, -r, -ro (rpict prints none).
  "$TPICT" -z x.z -e x.err -defaults > d || fail "-defaults with -z -e"
  grep -qE '^-(z|e|r|ro) ' d && fail "-defaults lists a file option"
  # Bad input: a z file that cannot be made.
  # shellcheck disable=SC2086
  "$TPICT" $DV -w- -z nodir/x.z "$DATA/depth.rad" > out 2> err
  [ $? -eq 2 ] || fail "-z nodir/x.z: status not 2"
  grep -qF "tpict: nodir/x.z: cannot open z-file: No such file or directory" err || fail "-z nodir: $(cat err)"
  expect=1; "$TPICT" -z > out 2> err; [ $? -eq $expect ] || fail "-z without a file: status"
  grep -qF "command line error at '-z'" err || fail "-z without a file: $(cat err)"
  ;;
errfile)
  # -e: messages are appended to the file after rpict's "*** PID" line;
  # stderr stays empty.
  printf 'void plastic p 0 0 5 .5 .5 .5 0 0\np polygon flat 0 0 9 0 0 0 1 0 0 2 0 0\n' > warn.rad
  "$TPICT" -vp .5 -1 1 -vd 0 1 -1 -x 8 -y 8 -e log.txt warn.rad > a.hdr 2> err || fail "tpict -e: $(cat err)"
  [ ! -s err ] || fail "-e: stderr not empty: $(cat err)"
  grep -q '^\*\*\*\*\*\*\*\*\*\*\*\*\*\*$' log.txt || fail "-e: no separator line: $(cat log.txt)"
  grep -qE '^\*\*\* PID +[0-9]+: tpict -vp .5 -1 1 -vd 0 1 -1 -x 8 -y 8 -e log.txt warn.rad$' log.txt ||
    fail "-e: PID line: $(cat log.txt)"
  grep -qF "tpict: warning - warn.rad:2: polygon 'flat': zero area" log.txt || fail "-e: the warning: $(cat log.txt)"
  # A second run appends; its error goes there too.
  "$APICT" -e log.txt missing.rad > out 2> err
  [ $? -eq 2 ] || fail "apict -e missing.rad: status not 2"
  [ ! -s err ] || fail "-e: stderr not empty: $(cat err)"
  [ "$(grep -c '^\*\*\* PID' log.txt)" = 2 ] || fail "-e: not appended: $(cat log.txt)"
  grep -qF "apict: missing.rad: cannot open file" log.txt || fail "-e: the error: $(cat log.txt)"
  # An option error comes before -e is taken (as rpict's): on stderr.
  "$CAPICT" -e log2.txt -qq room.rad > out 2> err
  [ $? -eq 1 ] || fail "-qq with -e: status"
  grep -qF "command line error at '-qq'" err || fail "-qq with -e: $(cat err)"
  # An error file that cannot be opened: status 2, nothing rendered.
  "$TPICT" -e nodir/log.txt room.rad > out 2> err
  [ $? -eq 2 ] || fail "-e nodir/log.txt: status not 2"
  [ ! -s out ] || fail "-e nodir/log.txt wrote a picture"
  ;;
recover)
  # An interrupted picture (cut in the middle of a scanline) is completed
  # by -ro in place, by -r to standard output, with its z file, in every
  # renderer: equal byte for byte to the uninterrupted picture at -ab 0 and
  # with -aa 0's Monte Carlo (no cache: each pixel on its own).
  for r in "$TPICT" "$APICT -ps 2" "$CAPICT"; do
    name=${r%% *}; name=${name##*/}
    for opts in "-ab 0" "-ab 1 -aa 0 -ad 16"; do
      # shellcheck disable=SC2086
      $r $VIEW -x 96 -y 300 $opts -z full.z room.rad > full.hdr 2> err || fail "$name $opts: $(cat err)"
      size=$(stat -c %s full.hdr)
      head -c $((size * 3 / 5)) full.hdr > part.hdr
      head -c $((96 * 4 * 170)) full.z > part.z
      # shellcheck disable=SC2086
      $r $VIEW -x 96 -y 300 $opts -z part.z -ro part.hdr room.rad > out 2> err || fail "$name -ro: $(cat err)"
      [ ! -s out ] || fail "$name -ro wrote to stdout"
      cmp -s <(pixels part.hdr) <(pixels full.hdr) || fail "$name $opts: -ro picture differs"
      cmp -s part.z full.z || fail "$name $opts: -ro z file differs"
      ls rf?????? > /dev/null 2>&1 && fail "$name -ro left its temporary file"
      # -r: to standard output, the old file removed (as rpict does).
      head -c $((size / 3)) full.hdr > old.hdr
      # shellcheck disable=SC2086
      $r $VIEW -x 96 -y 300 $opts -r old.hdr room.rad > new.hdr 2> err || fail "$name -r: $(cat err)"
      cmp -s <(pixels new.hdr) <(pixels full.hdr) || fail "$name $opts: -r picture differs"
      [ -e old.hdr ] && fail "$name -r left the old picture"
    done
  done
  # The view and resolution come from the old picture, as rpict's: other
  # -x -y -vp on the command line do not matter.
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 room.rad > v.hdr || fail "tpict 64x48"
  head -c 3000 v.hdr > vpart.hdr
  "$TPICT" -vp 1 1 1 -x 20 -y 20 -ro vpart.hdr room.rad 2> err || fail "-ro with other view: $(cat err)"
  cmp -s <(pixels vpart.hdr) <(pixels v.hdr) || fail "-ro did not take the old view and resolution"
  # A complete picture is copied, nothing rendered.
  cp v.hdr done.hdr
  "$TPICT" -ro done.hdr room.rad 2> err || fail "-ro of a complete picture: $(cat err)"
  cmp -s <(pixels done.hdr) <(pixels v.hdr) || fail "-ro of a complete picture changed it"
  ;;
recover_errors)
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 room.rad > v.hdr || fail "tpict 64x48"
  head -c 3000 v.hdr > part.hdr
  # Missing or unreadable recover files: rpict's warnings, then the whole
  # picture.
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 -r none.hdr room.rad > a.hdr 2> err || fail "-r none.hdr: $(cat err)"
  grep -qF 'tpict: warning - cannot open recover file "none.hdr"' err || fail "-r none.hdr: $(cat err)"
  cmp -s <(pixels a.hdr) <(pixels v.hdr) || fail "-r none.hdr: not the whole picture"
  printf 'garbage\n' > bad.hdr
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 -r bad.hdr room.rad > a.hdr 2> err || fail "-r bad.hdr: $(cat err)"
  grep -qF 'tpict: warning - bad recover file "bad.hdr" - not removed' err || fail "-r bad.hdr: $(cat err)"
  [ -e bad.hdr ] || fail "bad.hdr removed"
  # -ro on a file that is not there: a new output (rpict's ghost file).
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 -ro ghost.hdr room.rad > out 2> err || fail "-ro ghost.hdr: $(cat err)"
  grep -qF 'tpict: warning - new output file "ghost.hdr"' err || fail "-ro ghost.hdr: $(cat err)"
  cmp -s <(pixels ghost.hdr) <(pixels v.hdr) || fail "-ro ghost.hdr: not the whole picture"
  # Refused, nothing written and the old picture kept: another pixel
  # format, another scanline order, a z file shorter than the picture.
  cp part.hdr keep.hdr
  expect() {
    local text=$1; shift
    "$@" > out 2> err
    [ $? -eq 1 ] || fail "'$*': status not 1"
    grep -qF -- "$text" err || fail "'$*': $(cat err)"
    [ ! -s out ] || fail "'$*' wrote to stdout"
    cmp -s part.hdr keep.hdr || fail "'$*' changed the old picture"
  }
  expect "tpict: part.hdr: cannot recover: an RGBE picture, but the output is XYZE (-pXYZ)" "$TPICT" -pXYZ -ro part.hdr room.rad
  "$GETINFO" < v.hdr > /dev/null
  { sed -n '1,/^$/p' v.hdr | head -c -1; printf '\n+X 64 -Y 48\n'; } > flip.hdr 2> /dev/null
  expect "cannot recover: scanlines not in rpict's order (-Y N +X M)" "$TPICT" -r flip.hdr room.rad
  head -c 100 /dev/zero > short.z
  expect "tpict: short.z: z-file holds fewer scanlines than the recovered picture (0 of " "$TPICT" -z short.z -ro part.hdr room.rad
  "$TPICT" -ro > out 2> err; [ $? -eq 1 ] || fail "-ro without a file: status"
  grep -qF "command line error at '-ro'" err || fail "-ro without a file: $(cat err)"
  ;;
signals)
  # SIGINT, SIGTERM, SIGHUP during a render: rpict's message and status 3,
  # the scanlines finished so far in the output, and -ro completes it into
  # the uninterrupted picture. -aa 0's Monte Carlo makes it slow enough to
  # interrupt and keeps every pixel on its own.
  # Job control, so that background renders do not start with SIGINT
  # ignored (as a shell without it starts them; the renderers, as rpict,
  # leave an ignored signal ignored).
  set -m
  # 900 x 690: six bands of 128 scanlines for tpict.
  OPTS="$VIEW -x 900 -y 900 -ab 1 -aa 0 -ad 8 -n 2"
  # shellcheck disable=SC2086
  "$TPICT" $OPTS room.rad > full.hdr || fail "uninterrupted"
  header=$(sed -n '1,/^$/p' full.hdr | wc -c)
  for sig in INT TERM HUP; do
    # shellcheck disable=SC2086
    "$TPICT" $OPTS room.rad > part.hdr 2> err &
    pid=$!
    # After the first band of scanlines, before the last.
    running_until_bigger part.hdr $((header + 200)) $pid || fail "$sig: render ended before any scanline"
    kill -s $sig $pid
    wait $pid
    status=$?
    [ $status -eq 3 ] || fail "$sig: status $status, expected 3"
    case $sig in INT) word=Interrupt ;; TERM) word=Terminate ;; HUP) word=Hangup ;; esac
    grep -qF "tpict: signal - $word" err || fail "$sig: stderr $(cat err)"
    [ "$(stat -c %s part.hdr)" -lt "$(stat -c %s full.hdr)" ] || fail "$sig: the render finished anyway"
    # shellcheck disable=SC2086
    "$TPICT" $OPTS -ro part.hdr room.rad 2> err || fail "$sig: -ro: $(cat err)"
    cmp -s <(pixels part.hdr) <(pixels full.hdr) || fail "$sig: the recovered picture differs"
  done
  # capict and apict stop while sampling (no scanline written yet: they
  # write once the grid is whole); -ro then renders the whole picture.
  # The signal comes after 0.3 s of CPU time, well into the sampling
  # (about 3.5 s of CPU in all).
  for r in "$CAPICT" "$APICT"; do
    name=${r##*/}
    # shellcheck disable=SC2086
    $r $OPTS room.rad > cfull.hdr || fail "$name uninterrupted"
    # shellcheck disable=SC2086
    $r $OPTS room.rad > cpart.hdr 2> err &
    pid=$!
    busy_for $pid 30 || fail "$name: ended before 0.3 s of CPU time"
    kill -s TERM $pid
    wait $pid
    status=$?
    [ $status -eq 3 ] || fail "$name TERM: status $status, expected 3"
    grep -qF "$name: signal - Terminate" err || fail "$name TERM: stderr $(cat err)"
    [ ! -s cpart.hdr ] || fail "$name wrote scanlines before the grid was whole"
    # shellcheck disable=SC2086
    $r $OPTS -ro cpart.hdr room.rad 2> err || fail "$name -ro: $(cat err)"
    cmp -s <(pixels cpart.hdr) <(pixels cfull.hdr) || fail "$name: the recovered picture differs"
  done
  ;;
ambient_signal)
  # The ambient file after SIGTERM holds whole records only (67 bytes each
  # after the header and its 2-byte magic), and the next run loads them.
  # shellcheck disable=SC2086
  # One thread and a picture that takes seconds even on an idle machine;
  # the signal comes after 0.5 s of CPU time, whatever the load.
  "$TPICT" $VIEW -x 400 -y 800 -n 1 -ab 1 -aa .1 -ad 256 -as 64 -af amb.af room.rad > part.hdr 2> err &
  pid=$!
  running_until_bigger amb.af 0 $pid || fail "no ambient file"
  busy_for $pid 50 || fail "ended before 0.5 s of CPU time"
  kill -s TERM $pid
  wait $pid
  status=$?
  [ $status -eq 3 ] || fail "TERM: status $status, expected 3 ($(cat err))"
  header=$(od -An -v -tu1 -w1 amb.af | awk 'prev == 10 && $1 == 10 { print NR; exit } { prev = $1 }')
  size=$(stat -c %s amb.af)
  records=$(( (size - header - 2) / 67 ))
  [ $(( (size - header - 2) % 67 )) -eq 0 ] || fail "ambient file: $size bytes is not whole records"
  [ "$records" -gt 0 ] || fail "ambient file: no records synced at the signal"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 32 -y 24 -ab 1 -aa .1 -ad 256 -as 64 -af amb.af -t 1 room.rad > b.hdr 2> err || fail "the next run: $(cat err)"
  ;;
*)
  echo "unknown case $CASE"
  exit 2
  ;;
esac
[ "$FAILS" -eq 0 ]
