#!/bin/sh
# generators_cli_test.sh BINDIR: our genprism, genrev, genworm and gensurf
# programs (and xform, in the pipelines) over the corpus of
# tests/data/generators: the real programs' exit status and standard error
# (except the function language's messages, ours), and their output's lines
# (the content is generators_test's). Then the command lines the real ones
# crash on (they read past their arguments): usage, status 1.
set -u
bin=$(cd "$1" && pwd)
data=$(cd "$(dirname "$0")/data/generators" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
PATH=$bin:$PATH
export PATH
RAYPATH=.
export RAYPATH
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
while IFS='|' read -r name input command; do
  case $name in '#'* | '') continue ;; esac
  if [ -n "$input" ]; then in="$data/inputs/$input"; else in=/dev/null; fi
  status=0
  (cd "$data/inputs" && eval "$command") < "$in" > "$dir/out" 2> "$dir/err" || status=$?
  want=$(grep "^$name " "$data/expected/status.txt" | cut -d' ' -f2)
  [ "$status" = "$want" ] || fail "$name: status $status, wanted $want"
  case $name in
    *calerror*) [ -s "$dir/err" ] || fail "$name: no message" ;;
    *)
      if [ -f "$data/expected/$name.err" ]; then
        cmp -s "$dir/err" "$data/expected/$name.err" || fail "$name: stderr: $(cat "$dir/err")"
      elif [ -s "$dir/err" ]; then
        fail "$name: stderr: $(cat "$dir/err")"
      fi ;;
  esac
  # On an error in an expression the real ones have written their header
  # line already; ours write nothing.
  case $name in *calerror*) [ -s "$dir/out" ] && fail "$name: partial output"; continue ;; esac
  if [ "$(wc -l < "$dir/out")" != "$(wc -l < "$data/expected/$name.out")" ]; then
    fail "$name: $(wc -l < "$dir/out") lines of output, wanted $(wc -l < "$data/expected/$name.out")"
  fi
done < "$data/cases.txt"
crash() {  # crash USAGE-PREFIX ARGS...: refused with the usage line, status 1
  prefix=$1
  shift
  "$@" > "$dir/out" 2> "$dir/err"
  status=$?
  [ "$status" = 1 ] && [ ! -s "$dir/out" ] && grep -q "^Usage: $prefix" "$dir/err" || fail "crash case $*: status $status, $(cat "$dir/err")"
}
crash genprism genprism m p 3 0 0 1 0 0
crash genprism genprism m p 3 0 0 1 0 0 1 -l 0 0
crash genprism genprism m p 3 0 0 1 0 0 1 -r
crash genworm genworm m w t 0 0 .1 4 -e
crash genrev genrev m r t 1 4 -f
crash gensurf gensurf m s s t 0 2 2 -s -e
[ "$fails" = 0 ] && echo "generator programs: all checks passed"
exit "$fails"
