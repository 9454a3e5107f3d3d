#!/usr/bin/env bash
# Quick start 2: set up, build, and run the whole test suite through ctest.
# With --sanitize, builds into build-asan/ with AddressSanitizer and UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
if [[ "${1:-}" == "--sanitize" ]]; then
  export BUILD_DIR=build-asan BUILD_TYPE=RelWithDebInfo
  scripts/build.sh -DOCP_GROUP_SANITIZE=ON -DOCP_GROUP_BUILD_BENCH=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export OCP_GROUP_SANITIZED=1
else
  export BUILD_DIR=build
  scripts/build.sh
  scripts/install_python.sh  # the Release build: python3 -c "import ocp_group" from anywhere
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" --timeout 600
# ctest runs each case in its own process; once more all in one process, in random order, so that
# no case depends on another's leftovers (Catch2 prints the seed to repeat a failure with --rng-seed).
# Under the sanitizers the two [scale] cases (scale and origin invariance, about 4 minutes each
# there) run once, in ctest, to keep the suite's time down.
if [[ "${1:-}" == "--sanitize" ]]; then
  "$BUILD_DIR/tests/ocp_group_tests" --order rand --rng-seed time "~[scale]"
else
  "$BUILD_DIR/tests/ocp_group_tests" --order rand --rng-seed time
fi
