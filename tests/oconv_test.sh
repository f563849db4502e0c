#!/bin/sh
# oconv_test.sh OCONV GETBBOX DATA: our oconv and getbbox against real
# oconv's committed octrees and getbbox's output (see DATA/README.md for how
# they were made), then bad input.
set -u
oconv=$1 getbbox=$2 data=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
# The octree must equal real oconv's: run in the data folder so that the
# recorded file names and the header's command line are the same.
same() {  # same EXPECTED ARGS...
  want=$1
  shift
  (cd "$data" && RAYPATH=. "$oconv" "$@") > "$dir/out" 2> "$dir/err" || { fail "$want: status $?: $(cat "$dir/err")"; return; }
  cmp -s "$dir/out" "$data/$want" || fail "$want: octree differs from real oconv's"
}
same real_plain.oct every_type.rad
same real_f.oct -f every_type.rad
same real_n2.oct -n 2 every_type.rad
same real_n1_r32.oct -n 1 -r 32 every_type.rad
same real_r4.oct -r 4 every_type.rad
same real_b.oct -b -1 -1 -1 8 every_type.rad
same real_f_n3_r1024.oct -f -n 3 -r 1024 every_type.rad
same real_random_f.oct -f random.rad
same real_random_n4_r512.oct -n 4 -r 512 random.rad
same real_random_large.oct random_large.rad
same real_random_large_f_r64.oct -f -r 64 random_large.rad
# Instances (of chair.oct, transformed) and meshes (pyramid.rtm): their
# octree's or mesh's cube placed by the transform.
same real_room.oct room.rad
same real_room_f.oct -f room.rad
same real_room_n1_r64.oct -n 1 -r 64 room.rad
same real_meshes.oct meshes.rad
same real_meshes_f.oct -f meshes.rad
same real_meshes_n3_r256.oct -n 3 -r 256 meshes.rad
# More than 511 objects in a leaf at the smallest size: the same octree as
# real oconv's, and a "set overflow" warning for each object left out of
# each leaf, in real oconv's order (ours name the object's place too).
same real_overflow_r1.oct -r 1 overflow.rad
same real_crowd_r8.oct -r 8 crowd.rad
same real_crowd_f_r8.oct -f -r 8 crowd.rad
for c in overflow_r1 crowd_r8; do
  scene=${c%_r*} r=${c##*_r}
  (cd "$data" && RAYPATH=. "$oconv" -r "$r" "$scene.rad") 2> "$dir/err" > /dev/null || fail "$c: status $?"
  sed 's/^oconv: warning - set overflow in add2full (\(.*\))$/\1/' "$data/real_${c}_warnings.txt" > "$dir/want"
  sed -n 's/^oconv: warning: [^ ]*: set overflow in add2full (\(.*\))$/\1/p' "$dir/err" > "$dir/got"
  [ -s "$dir/want" ] && cmp -s "$dir/want" "$dir/got" || fail "$c: set overflow warnings differ from real oconv's: $(head -3 "$dir/err")"
  [ "$(wc -l < "$dir/err")" = "$(wc -l < "$data/real_${c}_warnings.txt")" ] || fail "$c: other warnings: $(grep -v overflow "$dir/err" | head -3)"
  (cd "$data" && RAYPATH=. "$oconv" -w -r "$r" "$scene.rad") 2> "$dir/err" > /dev/null
  [ -s "$dir/err" ] && fail "$c: -w: $(head -1 "$dir/err")"
done
# -i: objects added to an octree (its files re-read, or its frozen objects).
same real_i_add.oct -i real_room.oct add.rad
same real_i_frozen_add.oct -i real_room_f.oct add.rad
same real_i_n2_add.oct -n 2 -i real_room.oct add.rad
(cd "$data" && RAYPATH=. "$oconv" -i real_room_f.oct - < add.rad) > "$dir/out" 2> /dev/null
cmp -s "$dir/out" "$data/real_i_stdin.oct" || fail "-i with standard input: differs from real oconv's"
# Standard input makes a frozen octree (it cannot be read again); the tree
# and objects are those of -f.
(cd "$data" && "$oconv" -w - < random.rad) > "$dir/stdin.oct" 2> /dev/null
sed '1,/^$/d' "$data/real_random_f.oct" > "$dir/a"
sed '1,/^$/d' "$dir/stdin.oct" > "$dir/b"
cmp -s "$dir/a" "$dir/b" || fail "stdin: not the frozen octree"

# Warnings: as oconv's, on standard error; -w silences them.
(cd "$data" && "$oconv" every_type.rad) 2> "$dir/err" > /dev/null
grep -q "^oconv: warning: every_type.rad:22: polygon 'flat': zero area$" "$dir/err" || fail "warning: $(head -3 "$dir/err")"

# Bad input: message, status, and nothing on standard output.
check() {  # check NAME STATUS STDERR ARGS...
  name=$1 want_status=$2 want_err=$3
  shift 3
  (cd "$dir" && "$oconv" "$@") > "$dir/out" 2> "$dir/err"
  status=$?
  if [ "$status" != "$want_status" ] || [ "$(cat "$dir/err")" != "$want_err" ]; then
    fail "$name: status $status, stderr: $(cat "$dir/err") (wanted $want_status, $want_err)"
  elif [ -s "$dir/out" ]; then
    fail "$name: partial output on error"
  fi
}
printf 'void plastic m 0 0 5 .5 .5 .5 0 0\nm sphere s 0 0 4 0 0 0 1\n' > "$dir/good.rad"
printf 'void plastic m 0 0 5 .5 .5 .5 0 0\nm sphere s 0 0 3 0 0 0\n' > "$dir/bad.rad"
printf 'void plastic m 0 0 5 .5 .5 .5 0 0\nnone sphere s 0 0 4 0 0 0 1\n' > "$dir/undefined.rad"
check missing 2 'oconv: nowhere.rad: cannot open file: No such file or directory' nowhere.rad
check bad_count 1 "oconv: bad.rad:2: sphere 's': expected 4 real arguments, got 3" bad.rad
check undefined 1 "oconv: undefined.rad:2: sphere 's': undefined modifier 'none'" undefined.rad
check small_bounds 1 'oconv: boundary does not encompass scene' -b 0 0 0 1 good.rad
check unknown_option 1 "oconv: command line error at '-q'" -q good.rad
check bad_number 1 "oconv: command line error at '-n'" -n x good.rad
check b_and_i 1 "oconv: only one of '-b' or '-i'" -b 0 0 0 1 -i x.oct good.rad
printf 'void plastic m 0 0 5 .5 .5 .5 0 0\n!false\n' > "$dir/failing.rad"
check failing_command 1 'oconv: failing.rad:2: !false: exited with status 1' failing.rad
printf 'void instance i 1 nowhere.oct 0 0\n' > "$dir/instance.rad"
check missing_octree 2 'oconv: cannot find octree file "nowhere.oct"' instance.rad
printf 'void instance i 3 good.oct -t 1 0 0\n' > "$dir/transform.rad"
"$oconv" -f "$dir/good.rad" > "$dir/good.oct" 2> /dev/null
check bad_transform 1 "oconv: transform.rad:1: instance 'i': bad transform" transform.rad
printf 'not an octree\n' > "$dir/junk.oct"
check not_octree 1 'oconv: junk.oct: not an octree (no information header)' -i junk.oct good.rad
head -c 100 "$data/real_room.oct" > "$dir/truncated.oct"
check truncated 1 'oconv: truncated.oct: truncated octree (ends in the object indices)' -i truncated.oct good.rad
printf 'void sphere big 0 0 4 0 0 0 9\n' > "$dir/big.rad"
"$oconv" "$dir/good.rad" > "$dir/small.oct" 2> /dev/null
check outside_i 1 'oconv: boundary does not encompass scene' -i small.oct big.rad
"$oconv" "$dir/good.rad" > /dev/full 2> "$dir/err"
[ $? = 2 ] || fail "full: status not 2: $(cat "$dir/err")"

# getbbox: its output digit for digit, modifiers not needed.
bbox() {  # bbox EXPECTED ARGS...
  want=$1
  shift
  (cd "$data" && RAYPATH=. "$getbbox" "$@") > "$dir/out" 2> "$dir/err" || { fail "$want: status $?: $(cat "$dir/err")"; return; }
  cmp -s "$dir/out" "$data/$want" || fail "$want: $(cat "$dir/out") (wanted $(cat "$data/$want"))"
}
bbox real_bbox_every_type.txt every_type.rad
bbox real_bbox_room_h.txt -h room.rad
bbox real_bbox_meshes_add.txt -w meshes.rad add.rad
bbox real_bbox_geometry_only.txt geometry_only.rad
bbox real_bbox_command.txt '!cat every_type.rad'
(cd "$data" && "$getbbox" < /dev/null) > "$dir/out" 2>&1
cmp -s "$dir/out" "$data/real_bbox_empty.txt" || fail "getbbox of nothing: $(cat "$dir/out")"
(cd "$data" && RAYPATH=. "$getbbox" - < room.rad) > "$dir/out" 2>&1
cmp -s "$dir/out" "$data/real_bbox_stdin.txt" || fail "getbbox of stdin: $(cat "$dir/out")"
(cd "$dir" && "$getbbox" bad.rad) > "$dir/out" 2> "$dir/err"
[ $? = 1 ] && [ ! -s "$dir/out" ] && [ "$(cat "$dir/err")" = "getbbox: bad.rad:2: sphere 's': expected 4 real arguments, got 3" ] ||
  fail "getbbox bad input: $(cat "$dir/err")"
(cd "$dir" && "$getbbox" nowhere.rad) > "$dir/out" 2> "$dir/err"
[ $? = 2 ] && [ ! -s "$dir/out" ] || fail "getbbox missing file: $(cat "$dir/err")"
[ "$fails" = 0 ] && echo "oconv: all checks passed"
exit "$fails"
