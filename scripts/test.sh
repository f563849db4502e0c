#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs every test with
# CTest; then builds again with AddressSanitizer + UBSan and runs the tests there.
# Set CAPICT_NO_SANITIZE=1 to skip the sanitizer pass (e.g. while iterating).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh

jobs=$(nproc 2>/dev/null || echo 2)

echo "== release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${CAPICT_NO_SANITIZE:-0}" != "1" ]; then
  echo "== sanitizer build (ASan+UBSan) and tests"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAPICT_SANITIZE=ON -DCAPICT_BENCH=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE slow
fi
