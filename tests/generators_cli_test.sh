#!/bin/sh
# generators_cli_test.sh BINDIR [TPICT]: our genprism, genrev, genworm and gensurf
# programs (and xform, in the pipelines) over the corpus of
# tests/data/generators: the real programs' exit status and standard error
# (except the function language's messages, ours), and their output's lines
# (the content is generators_test's). Then the command lines the real ones
# crash on (they read past their arguments): usage, status 1. With TPICT,
# scenes whose inline generator commands (run in-process, no Radiance on
# PATH) render as the real programs' text does, smoothed ones through our
# lib/rev.cal and lib/surf.cal.
set -u
bin=$(cd "$1" && pwd)
data=$(cd "$(dirname "$0")/data/generators" && pwd)
dir=$(mktemp -d)
[ -n "${KEEP:-}" ] && echo "$dir"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$dir"' EXIT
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
if [ $# -ge 2 ]; then
  tpict=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
  cp -R "$data/inputs" "$dir/inputs"
  printf 'void light lamp 0 0 3 30 30 30\nlamp sphere sun 0 0 4 6 -8 10 1\nvoid plastic m 0 0 5 .6 .5 .4 0 0\n' > "$dir/head.rad"
  for name in inline_prism_xform inline_worm_xform inline_rev_xform inline_surf_xform; do
    command=$(grep "^$name|" "$data/cases.txt" | cut -d'|' -f3-)
    { cat "$dir/head.rad"; echo "!$command"; } > "$dir/inputs/inline.rad"
    { cat "$dir/head.rad"; cat "$data/expected/$name.out"; } > "$dir/real.rad"
    view="-vp 8 -12 10 -vd -8 12 -9 -vh 40 -vv 40 -x 48 -y 48 -ab 0 -ps 1 -pj 0 -dj 0"
    # shellcheck disable=SC2086
    (cd "$dir/inputs" && PATH=/usr/bin:/bin "$tpict" $view inline.rad) > "$dir/ours.hdr" 2> "$dir/err" ||
      fail "$name: tpict on the inline command: $(cat "$dir/err")"
    # shellcheck disable=SC2086
    "$tpict" $view "$dir/real.rad" > "$dir/real.hdr" 2> "$dir/err" || fail "$name: tpict on the real text: $(cat "$dir/err")"
    # The pictures, past their headers (which name the scene files).
    sed '1,/^$/d' "$dir/ours.hdr" > "$dir/ours.px"
    sed '1,/^$/d' "$dir/real.hdr" > "$dir/real.px"
    [ -s "$dir/ours.px" ] && cmp -s "$dir/ours.px" "$dir/real.px" || fail "$name: the pictures differ"
  done
fi
[ "$fails" = 0 ] && echo "generator programs: all checks passed"
exit "$fails"
