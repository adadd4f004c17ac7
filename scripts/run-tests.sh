#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs the whole CTest suite.
# GUI tests need an X server: the suite runs under xvfb-run; headless tests unset DISPLAY
# themselves, and tests that use the display take one CTest resource lock, so two of them never
# share its pointer and focus at once (see cmake/PvgridTesting.cmake).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
build_dir=${PVGRID_BUILD_DIR:-$root/build}
cd "$build_dir"
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j "$(nproc)" "$@"
