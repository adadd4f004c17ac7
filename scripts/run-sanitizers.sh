#!/usr/bin/env bash
# Builds pvgrid with AddressSanitizer and UndefinedBehaviorSanitizer (-DPVGRID_SANITIZE=ON, -O1
# with line tables) in BUILD_DIR (default build-asan/) and runs the test suite under them, the GUI
# tests under xvfb-run. Extra arguments go to ctest (e.g. -R test_core). The packaging tests are
# left out: they build and package release programs, which a sanitizer build is not.
# Leaks inside the system's graphics and desktop libraries are suppressed (scripts/lsan.supp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-asan}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE= -DCMAKE_CXX_FLAGS="-O1 -g1" \
  -DCMAKE_C_FLAGS="-O1 -g1" -DPVGRID_SANITIZE=ON
cmake --build "$build"
# (No strict_string_checks: libxkbcommon-x11 strndup()s unterminated buffers, which is legal.)
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The sanitizers make registration several times slower: lift QtTest's 5-minute function limit.
export QTEST_FUNCTION_TIMEOUT=3600000
cd "$build"
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -LE packaging "$@"
