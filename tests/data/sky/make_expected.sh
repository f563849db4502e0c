#!/bin/sh
# Runs real Radiance's gensky and gendaylit on each line of gensky.cases and
# gendaylit.cases (blank-separated words) and writes what they print, with
# their exit status, to gensky.expected and gendaylit.expected, one block
# per case:
#   === <the arguments>
#   status <exit status>
#   --- stdout
#   <standard output>
#   --- stderr
#   <standard error>
# Usage: sh make_expected.sh /path/to/radiance/bin   (writes beside itself)
set -euf
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for prog in gensky gendaylit; do
  out=$here/$prog.expected
  : >"$out"
  while IFS= read -r line; do
    case $line in '' | '#'*) continue ;; esac
    status=0
    # Run by name, as inline commands and scripts do (gendaylit puts its
    # argv[0] into its output).
    env PATH="$bin" "$prog" $line >"$tmp/out" 2>"$tmp/err" || status=$?
    for f in out err; do
      if [ -s "$tmp/$f" ] && [ "$(tail -c 1 "$tmp/$f" | od -An -c | tr -d ' ')" != '\n' ]; then
        echo "$prog $line: std$f does not end with a newline" >&2
        exit 1
      fi
    done
    { printf '=== %s\nstatus %d\n--- stdout\n' "$line" "$status"
      cat "$tmp/out"
      printf -- '--- stderr\n'
      cat "$tmp/err"; } >>"$out"
  done <"$here/$prog.cases"
done
