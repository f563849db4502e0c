#!/bin/sh
# oconv_test.sh OCONV DATA: our oconv against real oconv's committed octrees
# (see DATA/README.md for how they were made), then bad input.
set -u
oconv=$1 data=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
# The octree must equal real oconv's: run in the data folder so that the
# recorded file names and the header's command line are the same.
same() {  # same EXPECTED ARGS...
  want=$1
  shift
  # argv[0] is "oconv" in real oconv's header: run ours under that name.
  (cd "$data" && exec "$oconv" -w "$@") > "$dir/out" 2> "$dir/err" || { fail "$want: status $?: $(cat "$dir/err")"; return; }
  # Real oconv was run without -w: drop it from our header line.
  sed '2s/^oconv -w/oconv/' "$dir/out" > "$dir/out2" 2> /dev/null
  cmp -s "$dir/out2" "$data/$want" || fail "$want: octree differs from real oconv's"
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
"$oconv" "$dir/good.rad" > /dev/full 2> "$dir/err"
[ $? = 2 ] || fail "full: status not 2: $(cat "$dir/err")"
[ "$fails" = 0 ] && echo "oconv: all checks passed"
exit "$fails"
