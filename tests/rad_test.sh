#!/bin/sh
# rad_test.sh RAD OCONV CAPICT TPICT PFILT GETINFO DATA: our rad end to end with our
# oconv, renderers and pfilt on PATH: .rif files with several views (named,
# standard, from a view file) over an illum-free scene in an interior and an
# exterior zone; the pictures rad makes equal those of running the commands
# it prints by hand; files are remade only when out of date; -n -e -v -s -t
# -N and the renderer choice; bad .rif input gives "rad: file:line: reason",
# status 1 and nothing on standard output.
set -u
rad=$1 oconv=$2 capict=$3 tpict=$4 pfilt=$5 getinfo=$6 data=$7
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir "$dir/bin" "$dir/a" "$dir/b"
ln -s "$rad" "$dir/bin/rad"
ln -s "$oconv" "$dir/bin/oconv"
ln -s "$capict" "$dir/bin/capict"
ln -s "$tpict" "$dir/bin/tpict"
ln -s "$pfilt" "$dir/bin/pfilt"
PATH="$dir/bin:/usr/bin:/bin"
export PATH
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
for d in a b; do
  cp "$data/scene.rad" "$dir/$d/"
  echo "rview -vtv -vp 1 2 1.5 -vd 1 0 0 -vh 50 -vv 40" > "$dir/$d/v.vf"
  cat > "$dir/$d/room.rif" <<'RIF'
# An interior zone, medium quality: an overture fills the ambient file, the
# pictures are rendered at twice the resolution and reduced by pfilt.
scene= scene.rad
ZONE= I 0 6 0 4 0 3
QUALITY= Medium
DETAIL= L
INDIRECT= 1
AMBFILE= room.amb
RESOLUTION= 20
EXPOSURE= +1
view= inside -vp 3 2 1.5 -vd 1 0 0 -vh 60 -vv 45
view= X
view= file -vf v.vf
RIF
  cat > "$dir/$d/out.rif" <<'RIF'
# An exterior zone seen from above and from a corner, low quality.
scene= scene.rad
ZONE= E -4 10 -6 10 0 5
RES= 16 12
UP= Z
view= Z
view= xYZ
PICTURE= sky
RIF
done
cd "$dir/a" || exit 1

# -n: the commands, nothing made.
rad -n room.rif > plan.txt 2> err.txt || fail "rad -n: status $?: $(cat err.txt)"
[ -e room.oct ] && fail "rad -n made the octree"
grep -q '^	oconv scene.rad > room.oct$' plan.txt || fail "rad -n: no oconv: $(cat plan.txt)"
[ "$(grep -c '^	capict .* -x 64 -y 64 -ps 1 room.oct > /dev/null$' plan.txt)" = 3 ] || fail "rad -n: not 3 overtures"
[ "$(grep -c '^	pfilt -1 -e +1 -r .6 -x /2 -y /2 room_.*.unf > room_.*.hdr$' plan.txt)" = 3 ] || fail "rad -n: not 3 pfilt runs"
grep -q '^	capict -vf v.vf -x 40 -y 40 ' plan.txt || fail "rad -n: the view file's view"
rad -n out.rif > plan_out.txt 2> err.txt || fail "rad -n out.rif: status $?: $(cat err.txt)"
grep -q '^	capict -vtv -vp 3 2 12.5 -vd 0 0 -5 -vu 0 1 0 -vh 45 -vv 45 -x 16 -y 12 ' plan_out.txt ||
  fail "rad -n out.rif: the view from above: $(cat plan_out.txt)"

# The real run prints the same commands and makes the pictures.
rad room.rif > ran.txt 2> err.txt || fail "rad: status $?: $(cat err.txt)"
cmp -s plan.txt ran.txt || fail "rad printed other commands than rad -n: $(diff plan.txt ran.txt)"
rad out.rif > ran_out.txt 2> err.txt || fail "rad out.rif: status $?: $(cat err.txt)"
cmp -s plan_out.txt ran_out.txt || fail "rad out.rif printed other commands than rad -n"
for p in room_inside room_X room_file sky_Z sky_xYZ; do
  [ -s $p.hdr ] || fail "no $p.hdr"
done
ls ./*.unf > /dev/null 2>&1 && fail "raw pictures left: $(ls ./*.unf)"
# The same commands by hand, in a fresh folder: the same pictures.
(cd "$dir/b" && sed -n 's/^	//p' "$dir/a/plan.txt" "$dir/a/plan_out.txt" | sh) > /dev/null 2> err.txt ||
  fail "the printed commands by hand: $(cat err.txt)"
# Equal pictures: the same pixels, the same header but for the dates.
header() { "$getinfo" "$1" | grep -v -e '^	CAPDATE=' -e '^	GMT=' | sed 1d; }
for p in room_inside room_X room_file sky_Z sky_xYZ; do
  "$getinfo" - < $p.hdr > pixels_a
  "$getinfo" - < "$dir/b/$p.hdr" > pixels_b
  cmp -s pixels_a pixels_b || fail "$p.hdr: other pixels than the printed commands' picture"
  [ "$(header $p.hdr)" = "$(header "$dir/b/$p.hdr")" ] || fail "$p.hdr: another header than the printed commands' picture"
done
cmp -s room.oct "$dir/b/room.oct" || fail "room.oct differs from the printed oconv's"

# Up to date: nothing to do.
out=$(rad room.rif 2>&1) || fail "rad again: status $?"
[ -z "$out" ] || fail "rad again did something: $out"
# A missing picture: only its view.
rm room_X.hdr
rad -n room.rif > again.txt 2>&1
[ "$(grep -c capict again.txt)" = 2 ] && grep -q 'room_X.unf' again.txt && ! grep -q oconv again.txt ||
  fail "one missing picture: $(cat again.txt)"
# A newer scene file: the octree is rebuilt, the older ambient file removed,
# every view rendered again.
touch -d '2000-01-01' room.oct room.amb room_*.hdr
rad -n room.rif > again.txt 2>&1
grep -q '^	oconv scene.rad > room.oct$' again.txt && grep -q '^	rm -f room.amb$' again.txt &&
  [ "$(grep -c 'pfilt' again.txt)" = 3 ] || fail "newer scene: $(cat again.txt)"
# -t: touch instead of making.
rad -t room.rif > touched.txt 2>&1 || fail "rad -t: status $?"
grep -q '^	touch room.oct$' touched.txt && grep -q '^	touch room.amb$' touched.txt || fail "rad -t: $(cat touched.txt)"
out=$(rad -n room.rif 2>&1)
echo "$out" | grep -q oconv && fail "after rad -t the octree is still out of date"
echo "$out" | grep -q room_X || fail "after rad -t the missing picture is forgotten"

# -v, -s, -e, -N and the renderer (every picture to make).
rm -f room.oct room_*.hdr
rad -n -v file room.rif > v.txt
[ "$(grep -c 'capict -vf' v.txt)" = 2 ] && ! grep -q inside v.txt || fail "rad -v file: $(cat v.txt)"
rad -n -v 1 room.rif | grep -q room_inside.unf || fail "rad -v 1"
rad -n -v Yl room.rif | grep -q 'capict -vtl .*room_Yl.unf' || fail "rad -v Yl (a standard view)"
[ -z "$(rad -n -s room.rif)" ] || fail "rad -s printed something"
rad -n -e room.rif > e.txt
grep -q '^QUALITY=Medium$' e.txt && grep -q '^EYESEP=0.130000$' e.txt && grep -q '^view= X$' e.txt ||
  fail "rad -e: $(head -20 e.txt)"
rad -n -N 2 room.rif | grep -q '^	capict -n 2 -vp 3 2 1.5' || fail "rad -N 2: no -n 2 for capict"
rad -n -r tpict room.rif | grep -q '^	tpict -vp 3 2 1.5' || fail "rad -r tpict"
rad -n room.rif 'rpict= apict -pj 0' | grep -q '^	apict .*-pt .08 -pj 0 ' || fail "rpict= apict"
rad -n -r rpict room.rif 'rpict= apict' | grep -q '^	rpict -vp' || fail "-r beats rpict="
rad -n room.rif QUAL=H | grep -q 'pfilt -1 -e +1 -m .25 -x /3' || fail "a command-line assignment"

# Bad input: rad: file:line: reason, status 1, nothing on standard output.
bad() {  # bad EXPECTED_MESSAGE RIF_TEXT [ARGS]
  want=$1 text=$2
  shift 2
  printf '%b' "$text" > bad.rif
  rad -n bad.rif "$@" > out.txt 2> err.txt
  status=$?
  [ $status = 1 ] || fail "$want: status $status"
  [ -s out.txt ] && fail "$want: output on stdout: $(cat out.txt)"
  [ "$(cat err.txt)" = "$want" ] || fail "expected '$want', got '$(cat err.txt)'"
}
bad "rad: bad.rif:2: unknown variable 'FOO'" 'scene= scene.rad\nFOO= 1\n'
bad "rad: bad.rif:3: illegal value for qualitative variable 'QUALITY'" 'scene= scene.rad\nZONE= I 0 1 0 1 0 1\nQUAL= best\n'
bad "rad: bad.rif:1: illegal value for boolean variable 'PENUMBRAS'" 'PEN= maybe\nscene= scene.rad\n'
bad "rad: bad.rif:2: illegal value for integer variable 'INDIRECT'" 'scene= scene.rad\nIND= two\n'
bad "rad: bad.rif:2: bad value for variable 'ZONE'" 'scene= scene.rad\nZONE= I 0 1 0 1\n'
bad "rad: bad.rif:2: bad value for variable 'RESOLUTION'" 'scene= scene.rad\nRES= big\nZONE= I 0 1 0 1 0 1\n'
bad "rad: bad.rif:1: cannot find file 'nosuch.rad'" 'scene= nosuch.rad\n'
bad "rad: need 'OCTREE' or 'scene' or 'illum'" 'QUAL= L\n'
bad "rad: unknown setting: BOGUS=1" 'scene= scene.rad\n' BOGUS=1
rad -n -v nosuch room.rif > out.txt 2> err.txt
[ $? = 1 ] && [ ! -s out.txt ] && [ "$(cat err.txt)" = "rad: no view 'nosuch'" ] || fail "rad -v nosuch: $(cat err.txt)"
rad -n nosuch.rif > out.txt 2> err.txt
[ $? = 2 ] && [ "$(cat err.txt)" = "rad: nosuch.rif: cannot open" ] || fail "missing .rif: $(cat err.txt)"
rad -q room.rif > out.txt 2> err.txt && fail "rad -q accepted"

echo "rad: $fails failed"
[ "$fails" -eq 0 ]
