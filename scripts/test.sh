#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with
# CTest; then builds again with AddressSanitizer + UBSan and runs the tests there;
# then fuzzes the readers briefly with libFuzzer (when clang is there).
# Set CAPICT_NO_SANITIZE=1 / CAPICT_NO_FUZZ=1 to skip those passes while iterating.
# After the release tests, clang-tidy checks the naming convention (.clang-tidy)
# on the C++ files changed against ${CAPICT_TIDY_BASE:-HEAD~1} and uncommitted
# ones, or on every file with CAPICT_TIDY_ALL=1; CAPICT_NO_TIDY=1 skips it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

jobs=$(nproc 2>/dev/null || echo 2)
passed=0
failed=0
logdir=$(mktemp -d)
trap 'rm -rf "$logdir"' EXIT
# Each section's start with the seconds since this script began: CI's budget
# is 20 minutes on 2 cores, and these lines tell where it goes.
section() { echo "== $* (at ${SECONDS} s)"; }

# Runs ctest in build dir $1 (extra args after), adds its counts to the totals.
run_ctest() {
  local dir=$1
  shift
  local status=0
  ctest --test-dir "$dir" --output-on-failure -j"$jobs" "$@" 2>&1 | tee "$logdir/ctest.log" || status=$?
  local line total bad
  line=$(grep -E "tests passed, [0-9]+ tests? failed out of [0-9]+" "$logdir/ctest.log" | tail -n 1 || true)
  if [ -z "$line" ]; then
    echo "test.sh: ctest in $dir printed no summary" >&2
    failed=$((failed + 1))
    return
  fi
  total=$(echo "$line" | sed -E 's/.*out of ([0-9]+).*/\1/')
  bad=$(echo "$line" | sed -E 's/.*passed, ([0-9]+) tests? failed.*/\1/')
  passed=$((passed + total - bad))
  failed=$((failed + bad))
  if [ "$status" -ne 0 ] && [ "$bad" -eq 0 ]; then failed=$((failed + 1)); fi
}

section "release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
run_ctest build

# The C++ files clang-tidy checks, one a line: against a base commit, the .cpp
# and .h files changed since it, committed or not; otherwise every .cpp (headers
# are checked through the files that include them). Every file too when
# .clang-tidy itself changed, or when the base is missing (a fresh or shallow
# clone may have no HEAD~1): nothing then tells which files are unchecked
# (the whole tree takes a minute or two).
tidy_files() {
  local base=${CAPICT_TIDY_BASE:-HEAD~1}
  if [ "${CAPICT_TIDY_ALL:-0}" = "1" ]; then
    echo "test.sh: clang-tidy on every file (CAPICT_TIDY_ALL=1)" >&2
  elif ! git rev-parse -q --verify "$base^{commit}" >/dev/null 2>&1; then
    echo "test.sh: no commit $base here, clang-tidy on every file" >&2
  elif git diff --quiet "$base" -- .clang-tidy; then
    echo "test.sh: clang-tidy on the C++ files changed since $base" >&2
    { git diff --name-only --diff-filter=d "$base" -- '*.cpp' '*.h'
      git ls-files --others --exclude-standard -- '*.cpp' '*.h'; } | sort -u
    return
  else
    echo "test.sh: .clang-tidy changed since $base, clang-tidy on every file" >&2
  fi
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    { git ls-files -- '*.cpp'; git ls-files --others --exclude-standard -- '*.cpp'; } | sort -u
  else
    find . -name '*.cpp' -not -path './build*' -not -path './out/*' | sed 's#^\./##' | sort
  fi
}

if [ "${CAPICT_NO_TIDY:-0}" != "1" ]; then
  section "clang-tidy: naming convention"
  if ! command -v clang-tidy >/dev/null 2>&1; then
    echo "test.sh: clang-tidy is not installed, naming check skipped" >&2
  else
    tidy_status=0
    # Only the .cpp files this build compiles (bench/ and the fuzzers need their
    # own options, CAPICT_BENCH and CAPICT_FUZZ); headers take the flags of a
    # file beside them.
    here=$(pwd -P)
    grep -oE '"file": *"[^"]*"' build/compile_commands.json | sed -E 's/.*"file": *"([^"]*)"/\1/' \
      > "$logdir/tidy.built"
    : > "$logdir/tidy.skipped"
    tidy_files | while read -r f; do
      [ -f "$f" ] || continue
      case $f in
        *.h) printf '%s\n' "$f" ;;
        *) if grep -qxF "$here/$f" "$logdir/tidy.built"; then printf '%s\n' "$f"; else echo "$f" >> "$logdir/tidy.skipped"; fi ;;
      esac
    done > "$logdir/tidy.files"
    echo "test.sh: $(wc -l < "$logdir/tidy.files") files ($(wc -l < "$logdir/tidy.skipped") not in this build skipped)"
    # Any finding is an error, so clang-tidy's exit status tells.
    xargs -r -P"$jobs" -n 1 clang-tidy -p build --quiet --warnings-as-errors='*' < "$logdir/tidy.files" \
      > "$logdir/tidy.log" 2>&1 || tidy_status=$?
    # The findings with their lines and suggested names, without clang's counts.
    grep -vE "^[0-9]+ warnings? (generated|treated as errors?)\.?$" "$logdir/tidy.log" || true
    if [ "$tidy_status" -eq 0 ]; then
      passed=$((passed + 1))
    else
      echo "test.sh: clang-tidy found names that break .clang-tidy's convention (see above)" >&2
      failed=$((failed + 1))
    fi
  fi
fi

# The sanitizer tests and the fuzzers share one clang build (build-fuzz, as
# scripts/fuzz.sh configures it) so that the libraries are compiled once for
# both; clang also compiles this build about a quarter faster than gcc. -O1
# and line tables only: enough for the sanitizers and their stack traces, and
# this build is the largest part of CI's time. Without clang, gcc builds the
# sanitizer tests (build-asan) and the fuzzers are skipped.
export CAPICT_FUZZ_FLAGS="-O1 -gline-tables-only -DNDEBUG"
if [ "${CAPICT_NO_SANITIZE:-0}" != "1" ]; then
  if command -v clang++ >/dev/null 2>&1; then
    section "sanitizer build (clang, ASan+UBSan, with the fuzzers) and tests"
    sanitized=build-fuzz
    CC=clang CXX=clang++ cmake -S . -B "$sanitized" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$CAPICT_FUZZ_FLAGS" -DCAPICT_FUZZ=ON -DCAPICT_BENCH=OFF >/dev/null
  else
    section "sanitizer build (gcc, ASan+UBSan) and tests"
    sanitized=build-asan
    cmake -S . -B "$sanitized" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCAPICT_SANITIZE=ON -DCAPICT_BENCH=OFF >/dev/null
  fi
  cmake --build "$sanitized" -j"$jobs"
  # The slow conformance renders (label "slow") run in the release pass only.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 run_ctest "$sanitized" -LE slow
fi

if [ "${CAPICT_NO_FUZZ:-0}" != "1" ]; then
  section "fuzzing the readers (libFuzzer, ${CAPICT_FUZZ_SECONDS:-12} s each)"
  # With the sanitizer pass above, fuzz.sh finds its build made.
  if bash scripts/fuzz.sh "${CAPICT_FUZZ_SECONDS:-12}"; then
    passed=$((passed + 1))
  else
    echo "test.sh: a fuzzer found a problem (see above)" >&2
    failed=$((failed + 1))
  fi
fi

echo
echo "capict: $passed passed, $failed failed (${SECONDS} s)"
[ "$failed" -eq 0 ]
