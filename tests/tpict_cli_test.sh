#!/bin/bash
# End-to-end tests of tpict and apict: tpict_cli_test.sh CASE RENDER_BIN_DIR GETINFO_PATH [SHARED_DIR]
# Each case runs in a fresh temporary directory with a small scene of its own.
# Exit 0 = pass, anything else = fail.
set -u
CASE=$1 TPICT=$2/tpict APICT=$2/apict CAPICT=$2/capict GETINFO=$3 SHARED=${4:-}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/capict_tpict.XXXXXX")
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

# expect_fail_with STATUS TEXT CMD...: exit STATUS (1 bad input, 2 a system
# error), TEXT in stderr, empty stdout
expect_fail_with() {
  local want=$1 text=$2; shift 2
  "$@" > out 2> err
  local got=$?
  [ "$got" -eq "$want" ] || fail "'$*' exited $got, expected $want"
  grep -qF -- "$text" err || fail "'$*': stderr '$(cat err)' lacks '$text'"
  [ ! -s out ] || fail "'$*' wrote $(stat -c %s out) bytes to stdout"
}

case $CASE in
render)
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 64 -y 48 room.rad > a.hdr 2> err || fail "tpict failed: $(cat err)"
  [ "$("$GETINFO" -d < a.hdr | tr -s " ")" = "-Y 48 +X 64" ] || fail "resolution $("$GETINFO" -d < a.hdr)"
  "$GETINFO" < a.hdr > h
  grep -q '^tpict -vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x 64 -y 48$' h || fail "command line: $(cat h)"
  grep -q '^VIEW= -vtv -vp 2 0.2 1.5 -vd 0 1 -0.1 ' h || fail "VIEW line: $(grep VIEW h)"
  grep -q '^SOFTWARE= capict' h || fail "SOFTWARE line"
  grep -q '^FORMAT=32-bit_rle_rgbe$' h || fail "FORMAT line"
  grep -q '^PRIMARIES=' h || fail "PRIMARIES line"
  # The picture is not black: the lit room shows.
  [ "$(wc -c < a.hdr)" -gt 5000 ] || fail "picture suspiciously small (black?)"
  ;;
threads)
  # The same picture whatever the thread count (pixel bytes after the header).
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -n 1 room.rad | "$GETINFO" - > one || fail "-n 1"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -n 2 room.rad | "$GETINFO" - > two || fail "-n 2"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -n 3 room.rad | "$GETINFO" - > three || fail "-n 3"
  cmp -s one two || fail "-n 1 and -n 2 differ"
  cmp -s one three || fail "-n 1 and -n 3 differ"
  # -u+ draws other random numbers: the jittered picture changes.
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -u+ room.rad | "$GETINFO" - > other || fail "-u+"
  cmp -s one other && fail "-u+ gave the same picture as -u-"
  # Patterns evaluate in per-thread contexts: still the same picture, with
  # rand() and noise3() in them, through a mixture and a texture.
  cat > pat.cal <<'CAL'
grain = .6 + .3*rand(floor(Px*20) + 7*floor(Py*20)) + .1*noise3(Px*5, Py*5, Pz*5);
bump = .1*noise3x(Px*9, Py*9, Pz*9);
share = .5 + .5*sin(Pz*15);
CAL
  cat > pat.rad <<'SCENE'
void brightfunc grain 2 grain pat.cal
0
0
void texfunc bumps 4 bump 0 0 pat.cal
0
0
grain plastic wall 0 0 5 .6 .6 .6 0 0
bumps metal steel 0 0 5 .8 .8 .8 .9 .1
void plastic red 0 0 5 .7 .1 .1 .02 .05
void mixfunc mixed 4 red steel share pat.cal
0
0
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
mixed sphere ball 0 0 4 1.3 2 .6 .5
SCENE
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -n 1 -ab 1 -aa 0 -ad 16 pat.rad | "$GETINFO" - > pone || fail "patterns -n 1"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 80 -y 60 -n 2 -ab 1 -aa 0 -ad 16 pat.rad | "$GETINFO" - > ptwo || fail "patterns -n 2"
  [ -s pone ] || fail "no picture with patterns"
  cmp -s pone ptwo || fail "patterns: -n 1 and -n 2 differ"
  ;;
defaults)
  "$TPICT" -defaults > d || fail "-defaults failed"
  grep -qP '^-vtv\t\t\t\t# view type perspective$' d || fail "-vtv line"
  grep -qP '^-x  512      \t\t\t# x resolution$' d || fail "-x line"
  grep -qP '^-ab 0        \t\t\t# ambient bounces$' d || fail "-ab line"
  grep -qP '^-lw 1.00e-04\t\t\t# limit weight$' d || fail "-lw line"
  # The medium's lines as rpict prints them, and the values given.
  grep -qP '^-me 0.00e\+00 0.00e\+00 0.00e\+00\t# mist extinction coefficient$' d || fail "-me line"
  grep -qP '^-ma 0.000000 0.000000 0.000000\t# mist scattering albedo$' d || fail "-ma line"
  grep -qP '^-mg 0.000000\t\t\t# mist scattering eccentricity$' d || fail "-mg line"
  grep -qP '^-ms 0.000000\t\t\t# mist sampling distance$' d || fail "-ms line"
  "$CAPICT" -me .1 .2 .3 -ma .5 .5 .5 -mg .4 -ms .25 -defaults > d4 || fail "capict -defaults with the medium"
  grep -qP '^-me 1.00e-01 2.00e-01 3.00e-01\t' d4 || fail "-me not shown"
  grep -qP '^-mg 0.400000\t' d4 || fail "-mg not shown"
  "$TPICT" -ab 2 -vh 30 -defaults > d2 || fail "-defaults after options"
  grep -qP '^-ab 2 ' d2 || fail "-defaults does not show -ab 2"
  grep -qP '^-vh 30.000000\t' d2 || fail "-defaults does not show -vh 30"
  # $VAR words take their values from the environment main() passes down.
  OPTS="-ab 3 -vh 20" "$TPICT" '$OPTS' -defaults > d3 || fail "-defaults after \$OPTS"
  grep -qP '^-ab 3 ' d3 || fail "\$OPTS did not expand to -ab 3"
  OPTS="-ab 4" "$APICT" '$OPTS' -defaults | grep -qP '^-ab 4 ' || fail "apict: \$OPTS did not expand"
  ;;
errors)
  expect_fail_with 1 "command line error at '-qq'" "$TPICT" -qq room.rad
  expect_fail_with 1 "command line error at '-x'" "$TPICT" -x abc room.rad
  expect_fail_with 1 "command line error at '-bvx'" "$TPICT" -bvx room.rad
  expect_fail_with 1 "-o: bad output file specification" "$TPICT" -o 'x%s.hdr' room.rad
  # The global medium's options: out-of-range values are refused, with the option named.
  expect_fail_with 1 "-me: negative extinction coefficient" "$TPICT" -me .1 -.1 .1 room.rad
  expect_fail_with 1 "-ma: albedo outside 0..1" "$TPICT" -ma .5 1.5 .5 room.rad
  expect_fail_with 1 "-mg: eccentricity outside (-1, 1]" "$CAPICT" -mg -1 room.rad
  expect_fail_with 1 "-ms: negative sampling distance" "$APICT" -ms -1 room.rad
  printf 'void mist m 0 0 6 .1 .1 .1 2 2 2\nm sphere s 0 0 4 0 0 0 1\n' > badmist.rad
  expect_fail_with 1 "tpict: badmist.rad:1: mist 'm': scattering albedo outside 0..1" "$TPICT" badmist.rad
  expect_fail_with 1 "standard input: not an octree" "$TPICT" -vp 0 0 0 < /dev/null
  expect_fail_with 2 "tpict: missing.rad: cannot open file: No such file or directory" "$TPICT" missing.rad
  printf 'void plastic p 0 0 4 1 1 1 0\n' > bad.rad
  expect_fail_with 1 "tpict: bad.rad:1: plastic 'p': expected 5 real arguments, got 4" "$TPICT" bad.rad
  # A tensor tree without visible-light data is refused at load, naming the file.
  printf '<WindowElement><Optical><Layer><DataDefinition><IncidentDataStructure>TensorTree3</IncidentDataStructure></DataDefinition></Layer></Optical></WindowElement>\n' > tree.xml
  printf 'void BSDF b 6 0 tree.xml 0 0 1 .\n0\n0\nb sphere s 0 0 4 0 0 0 1\n' > unsup.rad
  expect_fail_with 1 "tpict: unsup.rad:1: BSDF 'b': tree.xml:1: no visible-light tensor tree" "$TPICT" unsup.rad
  # WGMDfunc naming a modifier that is not there (rpict stops on it too, at
  # the first ray that needs it).
  printf 'void plastic p 0 0 5 1 1 1 0 0\nvoid WGMDfunc wg 13 shine .1 .1 .1 void 0 0 0 void 1 0 0 .\n0\n9 .5 .5 .5 .05 0 0 0 0 0\nwg sphere s 0 0 4 0 0 0 1\n' > wgmd.rad
  expect_fail_with 1 "tpict: wgmd.rad:2: WGMDfunc 'wg': unknown specular reflection modifier 'shine'" "$TPICT" wgmd.rad
  # antimatter cutting a modifier not defined before it (rpict only warns:
  # the hole would silently be missing).
  printf 'void plastic p 0 0 5 1 1 1 0 0\nvoid antimatter a 2 void wal 0 0\na sphere s 0 0 4 0 0 0 1\n' > anti.rad
  expect_fail_with 1 "tpict: anti.rad:2: antimatter 'a': undefined modifier 'wal'" "$TPICT" anti.rad
  # A function file the scene names is looked for when the scene is loaded.
  printf 'void brightfunc b 2 x x.cal 0 0\nb plastic p 0 0 5 1 1 1 0 0\np sphere s 0 0 4 0 0 0 1\n' > nofile.rad
  expect_fail_with 1 "tpict: nofile.rad:1: brightfunc 'b': cannot find function file \"x.cal\"" "$TPICT" nofile.rad
  printf 'void brightfunc b 2 y+ . 0 0\nb plastic p 0 0 5 1 1 1 0 0\np sphere s 0 0 4 0 0 0 1\n' > syntax.rad
  expect_fail_with 1 "tpict: syntax.rad:1: brightfunc 'b'" "$TPICT" syntax.rad
  # dielectric and interface: an index that is not positive, a wrong count.
  printf 'void dielectric d 0 0 5 1 1 1 -1.5 0\nd sphere s 0 0 4 0 0 0 1\n' > badindex.rad
  expect_fail_with 1 "tpict: badindex.rad:1: dielectric 'd': the refractive index must be positive, not -1.500000" \
    "$TPICT" badindex.rad
  printf 'void interface i 0 0 7 1 1 1 1.5 1 1 1\n' > badcount.rad
  expect_fail_with 1 "tpict: badcount.rad:1: interface 'i': expected 8 real arguments, got 7" "$TPICT" badcount.rad
  expect_fail_with 1 "illegal horizontal view size" "$TPICT" -vh 200 room.rad
  # Ambient files: one that cannot be created is a system error, one that is
  # not an ambient file bad input.
  # shellcheck disable=SC2086
  expect_fail_with 2 "tpict: nodir/amb.af: cannot create ambient file: No such file or directory" \
    "$TPICT" $VIEW -x 8 -y 8 -ab 1 -af nodir/amb.af room.rad
  printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 1\n\200\200\200\200' > pic.af
  # shellcheck disable=SC2086
  expect_fail_with 1 "tpict: pic.af: format '32-bit_rle_rgbe' is not Radiance_ambval" \
    "$TPICT" $VIEW -x 8 -y 8 -ab 1 -af pic.af room.rad
  # Standard output that cannot be written.
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 16 -y 16 room.rad > /dev/full 2> err
  st=$?
  [ "$st" -eq 2 ] || fail "tpict > /dev/full exited $st, expected 2"
  grep -qF "tpict: <stdout>: write error: No space left on device" err || fail "tpict > /dev/full: $(cat err)"
  expect_fail_with 2 "cannot expand '\$CAPICT_UNSET_VAR'" env -u CAPICT_UNSET_VAR "$TPICT" '$CAPICT_UNSET_VAR' room.rad
  # Inline xform commands find their files along the RAYPATH main() passes down.
  mkdir lib && printf 'void plastic p 0 0 5 1 1 1 0 0\np sphere s 0 0 4 2 2 1 .5\n' > lib/ball.rad
  printf '!xform ball.rad\n' > viaraypath.rad
  RAYPATH=.:lib "$TPICT" -x 8 -y 8 viaraypath.rad > /dev/null 2> err || fail "RAYPATH=.:lib: $(cat err)"
  expect_fail_with 2 'cannot find file "ball.rad"' env RAYPATH=. "$TPICT" -x 8 -y 8 viaraypath.rad
  ;;
ambient_file)
  # -af writes Radiance's ambient file; a second run seeded by it traces far
  # fewer rays (counted in the -t report's last line).
  rays() { sed -n 's/^tpict: \([0-9]*\) rays, 100.00%.*/\1/p' "$1"; }
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 48 -y 36 -ab 1 -af amb.af -t 1000 room.rad > a.hdr 2> first || fail "first -af run: $(cat first)"
  "$GETINFO" amb.af | grep -q 'FORMAT=Radiance_ambval' || fail "ambient file header"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 48 -y 36 -ab 1 -af amb.af -t 1000 room.rad > b.hdr 2> second || fail "second -af run"
  r1=$(rays first) r2=$(rays second)
  [ -n "$r1" ] && [ -n "$r2" ] || fail "no ray counts: $(cat first second)"
  [ "$r2" -lt $((r1 / 4)) ] || fail "seeded run traced $r2 rays, the first $r1"
  # The -t report ends with the cache's size; the seeded run holds at least
  # the records it read.
  records() { sed -n 's/^tpict: ambient cache \([0-9]*\) records, [0-9]* bytes$/\1/p' "$1"; }
  c1=$(records first) c2=$(records second)
  [ -n "$c1" ] && [ "$c1" -gt 0 ] || fail "no cache size in the report: $(cat first)"
  [ -n "$c2" ] && [ "$c2" -ge "$c1" ] || fail "seeded cache holds $c2 records, the file $c1"
  ;;
apict)
  # apict -ps 1 traces every cell: the same picture as tpict for the same seed.
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 90 -y 70 room.rad | "$GETINFO" - > t || fail "tpict"
  # shellcheck disable=SC2086
  "$APICT" $VIEW -x 90 -y 70 -ps 1 room.rad | "$GETINFO" - > a1 || fail "apict -ps 1"
  cmp -s t a1 || fail "apict -ps 1 differs from tpict"
  # With wider spacing it interpolates: not the same bytes, same resolution.
  # shellcheck disable=SC2086
  "$APICT" $VIEW -x 90 -y 70 -ps 6 -pt .1 room.rad > a6.hdr || fail "apict -ps 6"
  # 90x70 fitted to the view aspect (-vv 55 over -vh 70), as rpict fits it.
  [ "$("$GETINFO" -d < a6.hdr | tr -s " ")" = "-Y 67 +X 90" ] || fail "apict resolution"
  "$GETINFO" - < a6.hdr > a6
  cmp -s t a6 && fail "apict -ps 6 traced every cell"
  # Deterministic whatever the thread count.
  # shellcheck disable=SC2086
  "$APICT" $VIEW -x 90 -y 70 -ps 6 -pt .1 -n 1 room.rad | "$GETINFO" - > b1
  # shellcheck disable=SC2086
  "$APICT" $VIEW -x 90 -y 70 -ps 6 -pt .1 -n 2 room.rad | "$GETINFO" - > b2
  cmp -s b1 b2 || fail "apict -n 1 and -n 2 differ"
  ;;
ambient_threads)
  # With the irradiance cache the fill order is fixed by the image's tiles
  # (AmbientCalculator::runTasks): every renderer gives the same picture,
  # and the same -af file, whatever the thread count, and apict -ps 1 still
  # equals tpict. Cornell at 64x64 cells, one bounce.
  SCENE="$SHARED/scenes/cornell"
  [ -f "$SCENE/cornell.rad" ] || { echo "SKIP: no $SCENE/cornell.rad"; exit 0; }
  cp "$SCENE/cornell.rad" "$SCENE/cornell.vf" .
  opts=(-vf cornell.vf -x 64 -y 64 -ab 1)
  for n in 1 2 4; do
    "$TPICT" "${opts[@]}" -n $n -af t$n.amb cornell.rad | "$GETINFO" - > t$n || fail "tpict -n $n"
    "$APICT" "${opts[@]}" -n $n cornell.rad | "$GETINFO" - > a$n || fail "apict -n $n"
    "$CAPICT" "${opts[@]}" -n $n cornell.rad | "$GETINFO" - > c$n || fail "capict -n $n"
  done
  # The records after the header (its dates may differ).
  for n in 1 2 4; do sed '1,/^$/d' t$n.amb > r$n; done
  for n in 2 4; do
    cmp -s t1 t$n || fail "tpict -n 1 and -n $n differ"
    cmp -s a1 a$n || fail "apict -n 1 and -n $n differ"
    cmp -s c1 c$n || fail "capict -n 1 and -n $n differ"
    cmp -s r1 r$n || fail "tpict -af records of -n 1 and -n $n differ"
  done
  [ "$(stat -c %s r1)" -gt 1000 ] || fail "the -af file holds no records"
  "$APICT" "${opts[@]}" -n 2 -ps 1 cornell.rad | "$GETINFO" - > ap || fail "apict -ps 1"
  cmp -s t1 ap || fail "apict -ps 1 differs from tpict with the cache"
  # The cache is really used (not -av everywhere): -ab 0 gives another picture.
  "$TPICT" -vf cornell.vf -x 64 -y 64 -ab 0 -n 2 cornell.rad | "$GETINFO" - > t0 || fail "tpict -ab 0"
  cmp -s t1 t0 && fail "-ab 1 gives the -ab 0 picture"
  # -ao- publishes records as threads make them: the picture is still a
  # picture of the scene (its bytes may differ between thread counts).
  "$TPICT" "${opts[@]}" -n 2 -ao- cornell.rad > fast.hdr || fail "tpict -ao-"
  [ "$("$GETINFO" -d < fast.hdr | tr -s " ")" = "-Y 64 +X 64" ] || fail "tpict -ao- resolution"
  ;;
warnings)
  # The scene's warnings go to stderr in Radiance's form; -w turns them off.
  cat room.rad > warn.rad
  printf 'wall polygon flat 0 0 9 1 1 1  2 2 2  3 3 3\n' >> warn.rad
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 16 -y 12 warn.rad > a.hdr 2> err || fail "tpict failed: $(cat err)"
  grep -q "^tpict: warning - warn.rad:9: polygon 'flat': zero area$" err || fail "no zero-area warning: $(cat err)"
  # shellcheck disable=SC2086
  "$TPICT" $VIEW -x 16 -y 12 -w warn.rad > b.hdr 2> err || fail "tpict -w failed: $(cat err)"
  [ ! -s err ] || fail "-w still printed: $(cat err)"
  "$GETINFO" - < a.hdr > pa
  "$GETINFO" - < b.hdr > pb
  cmp -s pa pb || fail "-w changed the picture"
  ;;
ambient_exclude)
  # -ae/-ai (and -aE/-aI files): excluded modifiers take -av as at -ab 0.
  render() { "$TPICT" $VIEW -x 32 -y 24 -n 1 -av .1 .1 .1 "$@" room.rad | "$GETINFO" -; }
  render -ab 0 > none || fail "-ab 0"
  render -ab 1 > all || fail "-ab 1"
  cmp -s none all && fail "-ab 1 gave the -ab 0 picture"
  render -ab 1 -ae wall -ae red -ae steel > ex || fail "-ae"
  cmp -s ex none || fail "every modifier excluded differs from -ab 0"
  printf 'wall red\n steel\n' > names
  render -ab 1 -aE names > exf || fail "-aE"
  cmp -s exf none || fail "-aE names differs from -ae of each"
  # The file is found along RAYPATH, as rpict finds it.
  mkdir alib && mv names alib/
  RAYPATH=.:alib render -ab 1 -aE names > exr || fail "-aE along RAYPATH"
  cmp -s exr none || fail "-aE names along RAYPATH differs from -ae of each"
  render -ab 1 -ai panel > inc || fail "-ai"
  cmp -s inc none || fail "only the lamp included differs from -ab 0"
  render -ab 1 -ae wall > part || fail "-ae wall"
  cmp -s part none && fail "-ae wall alone gave the -ab 0 picture"
  cmp -s part all && fail "-ae wall changed nothing"
  # Switching between exclude and include starts the set afresh.
  render -ab 1 -ae red -ai wall -ai red -ai steel > sw || fail "-ae then -ai"
  cmp -s sw all || fail "-ai after -ae kept the excluded name"
  render -ab 1 -ai wall -ae red > sw2 || fail "-ai then -ae"
  render -ab 1 -ae red > red || fail "-ae red"
  cmp -s sw2 red || fail "-ae after -ai kept the included name"
  # An empty include file includes nothing: every surface takes -av.
  : > empty
  render -ab 1 -aI empty > inc0 || fail "-aI empty"
  cmp -s inc0 none || fail "-aI of an empty file differs from -ab 0"
  # Names are the surfaces' own modifiers as written (an alias is its own name).
  sed -e 's/^red sphere ball/paint sphere ball/' -e '/^void plastic red /a void alias paint red' room.rad > aliased.rad
  "$TPICT" $VIEW -x 32 -y 24 -n 1 -av .1 .1 .1 -ab 1 -ae paint aliased.rad | "$GETINFO" - > ap || fail "-ae paint"
  "$TPICT" $VIEW -x 32 -y 24 -n 1 -av .1 .1 .1 -ab 1 -ae red aliased.rad | "$GETINFO" - > ar || fail "-ae red (aliased)"
  cmp -s ap ar && fail "-ae of an alias and of its material gave the same picture"
  cmp -s ap red || fail "-ae paint on the aliased ball differs from -ae red on the ball"
  expect_fail_with 2 "tpict: nowhere: cannot find ambient exclude file" "$TPICT" -ab 1 -aE nowhere room.rad
  ;;
*)
  echo "unknown case $CASE"
  exit 2
  ;;
esac
[ "$FAILS" -eq 0 ]
