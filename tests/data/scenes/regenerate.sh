#!/bin/sh
# Remakes expected/*.out with real Radiance xform and genbox (they must be on
# PATH, first). Run from this folder.
set -e
grep -v '^#' cases.txt | while IFS='|' read -r name args; do
  # shellcheck disable=SC2086
  xform $args > "expected/$name.out"
done
grep -v '^#' genbox_cases.txt | while IFS='|' read -r name args; do
  # shellcheck disable=SC2086
  genbox $args > "expected/$name.out"
done
