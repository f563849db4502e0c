#!/bin/sh
# Remakes expected/ with the real Radiance generators, which must be first on
# PATH (PATH=/work/radiance/bin:$PATH RAYPATH=.:/work/radiance/lib). Not run
# by the tests (CI has no Radiance): they read what this wrote.
set -eu
cd "$(dirname "$0")"
rm -rf expected && mkdir expected
: > expected/status.txt
grep -v '^#' cases.txt | while IFS='|' read -r name input command; do
  if [ -n "$input" ]; then in="inputs/$input"; else in=/dev/null; fi
  status=0
  (cd inputs && eval "$command") < "$in" > "expected/$name.out" 2> "expected/$name.err" || status=$?
  [ -s "expected/$name.err" ] || rm "expected/$name.err"
  echo "$name $status" >> expected/status.txt
done
