#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with
# CTest; then builds again with AddressSanitizer + UBSan and runs the tests there;
# then fuzzes the readers briefly with libFuzzer (when clang is there).
# Set CAPICT_NO_SANITIZE=1 / CAPICT_NO_FUZZ=1 to skip those passes while iterating.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

jobs=$(nproc 2>/dev/null || echo 2)
passed=0
failed=0
logdir=$(mktemp -d)
trap 'rm -rf "$logdir"' EXIT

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

echo "== release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
run_ctest build

if [ "${CAPICT_NO_SANITIZE:-0}" != "1" ]; then
  echo "== sanitizer build (ASan+UBSan) and tests"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAPICT_SANITIZE=ON -DCAPICT_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  # The slow conformance renders (label "slow") run in the release pass only.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 run_ctest build-asan -LE slow
fi

if [ "${CAPICT_NO_FUZZ:-0}" != "1" ]; then
  echo "== fuzzing the readers (libFuzzer, ${CAPICT_FUZZ_SECONDS:-20} s each)"
  if bash scripts/fuzz.sh "${CAPICT_FUZZ_SECONDS:-20}"; then
    passed=$((passed + 1))
  else
    echo "test.sh: a fuzzer found a problem (see above)" >&2
    failed=$((failed + 1))
  fi
fi

echo
echo "capict: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
