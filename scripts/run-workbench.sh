#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and opens the workbench on the
# bundled sample data. Without a display it says so and renders the sample's step-through images
# headless (OSMesa, no X server) into demo-images/ instead. Extra arguments go to the workbench.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
build_dir=${PVGRID_BUILD_DIR:-$root/build}
sample="$root/sample_data/box-room"

if [[ -n ${DISPLAY:-} || -n ${WAYLAND_DISPLAY:-} ]]; then
  exec "$build_dir/app/workbench/pvgrid-workbench" "$sample" --hide-ceiling "$@"
fi

out="$root/demo-images"
echo "pvgrid: no display (DISPLAY is unset): rendering the sample's step-through headless into $out"
"$build_dir/app/cli/pvgrid" render "$sample" --steps --side-by-side --filter rbf --clip-z 2.4 --out "$out"
echo "pvgrid: wrote $(find "$out" -name '*.png' | wc -l) images to $out"
