#!/bin/bash
# obj2mesh end to end: obj2mesh_cli_test.sh OBJ2MESH DATADIR
# Our obj2mesh on the OBJ files of tests/data/meshes must write the very
# bytes real obj2mesh wrote (the .rtm files there, README.md); options, file
# arguments and errors as the real one takes them, nothing written on failure.
set -u
O2M=$1 DATA=$2
WORK=$(mktemp -d "${TMPDIR:-/tmp}/capict_obj2mesh.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
FAILS=0
fail() { echo "FAIL: $*"; FAILS=$((FAILS + 1)); }
cp "$DATA"/*.obj "$DATA"/mats.rad "$DATA"/alias_mats.rad "$WORK"/ && cd "$WORK" || exit 2

for m in smooth flat tex torus soup; do
  "$O2M" -a mats.rad "$m.obj" "$m.rtm" 2> err || fail "$m: exit $?: $(cat err)"
  cmp -s "$m.rtm" "$DATA/$m.rtm" || fail "$m.rtm differs from real obj2mesh's"
  [ -s err ] && fail "$m: warnings: $(cat err)"
done
# -v: real obj2mesh's statistics on stderr, byte for byte, after the mesh.
for m in smooth flat tex torus soup; do
  "$O2M" -v -a mats.rad "$m.obj" v.rtm 2> stats || fail "$m -v: exit $?: $(cat stats)"
  cmp -s stats "$DATA/real_stats_$m.txt" || fail "$m -v: statistics differ: $(cat stats)"
done
# Aliases among the materials (plain, of aliases, with a modifier of their
# own) are stored as real obj2mesh stores them.
"$O2M" -v -a alias_mats.rad alias.obj alias.rtm 2> stats || fail "aliases: exit $?: $(cat stats)"
cmp -s alias.rtm "$DATA/alias.rtm" || fail "alias.rtm differs from real obj2mesh's"
cmp -s stats "$DATA/real_stats_alias.txt" || fail "aliases -v: statistics differ: $(cat stats)"
# More than 511 triangles in a leaf at the smallest size (-r 1): split
# further, to 1/256 of it, as real obj2mesh does.
"$O2M" -v -r 1 scatter.obj scatter.rtm 2> stats || fail "-r 1: exit $?: $(cat stats)"
cmp -s scatter.rtm "$DATA/scatter_r1.rtm" || fail "scatter.rtm (-r 1) differs from real obj2mesh's"
cmp -s stats "$DATA/real_stats_scatter_r1.txt" || fail "-r 1 -v: statistics differ: $(cat stats)"
# Standard input to standard output: the same mesh, the header without files.
"$O2M" -a mats.rad < tex.obj > stdin.rtm || fail "stdin: exit $?"
head -2 stdin.rtm | tail -1 | grep -qx 'obj2mesh -a mats.rad' || fail "stdin: header line $(head -2 stdin.rtm | tail -1)"
[ "$(tail -c +40 stdin.rtm | wc -c)" -gt 1000 ] || fail "stdin: short output"
# -l finds the material file along RAYPATH.
mkdir lib && mv mats.rad lib/
RAYPATH=.:lib "$O2M" -l mats.rad tex.obj lib.rtm || fail "-l: exit $?"
cmp -s <(tail -c +60 lib.rtm) <(tail -c +60 "$DATA/tex.rtm") || fail "-l: a different mesh"
RAYPATH=. "$O2M" -l mats.rad tex.obj none.rtm 2> err; [ $? -eq 2 ] || fail "-l missing: not exit 2"
grep -q "cannot find library material: 'mats.rad'" err || fail "-l missing: $(cat err)"
[ -e none.rtm ] && fail "-l missing: output written"
mv lib/mats.rad .
# Bad input: file:line, exit 1, no output.
printf 'v 0 0 0\nv 1 2\n' > bad.obj
"$O2M" bad.obj bad.rtm 2> err; [ $? -eq 1 ] || fail "bad vertex: not exit 1"
[ "$(cat err)" = "obj2mesh: bad.obj:2: bad vertex" ] || fail "bad vertex: '$(cat err)'"
[ -e bad.rtm ] && fail "bad vertex: output written"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl nosuch\nf 1 2 3\n' > undef.obj
"$O2M" -a mats.rad undef.obj x.rtm 2> err; [ $? -eq 1 ] || fail "undefined modifier: not exit 1"
[ "$(cat err)" = 'obj2mesh: undef.obj:5: undefined modifier "nosuch"' ] || fail "undefined: '$(cat err)'"
"$O2M" a.obj b.rtm c 2> err; [ $? -eq 1 ] || fail "three files: not exit 1"
grep -q "too many file arguments" err || fail "three files: '$(cat err)'"
"$O2M" nosuch.obj 2> err > /dev/null; [ $? -eq 2 ] || fail "missing input: not exit 2"
# Warnings, and -w.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nvp 1 2\n' > warn.obj
"$O2M" warn.obj w.rtm 2> err || fail "warnings: exit $?"
grep -q "warning: warn.obj:6: zero area triangle" err || fail "no zero-area warning: '$(cat err)'"
grep -q "warning: 1 of 7 statements unrecognized" err || fail "no unrecognized warning: '$(cat err)'"
"$O2M" -w warn.obj w.rtm 2> err || fail "-w: exit $?"
[ -s err ] && fail "-w: '$(cat err)'"
[ $FAILS -eq 0 ] && echo "obj2mesh: all passed"
exit $((FAILS > 0))
