#!/usr/bin/env bash
# Builds the Debian packages pvgrid and pvgrid-dev with CPack and checks what they hold.
#
#   scripts/package.sh [BUILD_DIR]             configure (when new), build the programs, package, check
#   scripts/package.sh --no-build [BUILD_DIR]  package the programs already built there, check
#   scripts/package.sh --check [BUILD_DIR]     only check BUILD_DIR/packages/*.deb
#
# BUILD_DIR defaults to $PVGRID_BUILD_DIR or build/. The packages land in BUILD_DIR/packages.
# The check (dpkg-deb) fails unless pvgrid_*.deb holds both programs, the desktop entry, every
# icon size, the AppStream metainfo and the README, has dpkg-shlibdeps' dependencies, and
# pvgrid-dev_*.deb holds the headers, the library and the CMake package; the desktop entry and
# the metainfo inside the package are validated (desktop-file-validate when installed,
# appstreamcli validate --no-net), and both packaged programs must run --version.
# See docs/packaging.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
app_id=io.github.pvgrid.Workbench

mode=all
case ${1:-} in
--no-build) mode=package && shift ;;
--check) mode=check && shift ;;
-h | --help) awk 'NR > 1 && !/^#/ {exit} NR > 1 {sub(/^# ?/, ""); print}' "${BASH_SOURCE[0]}" && exit 0 ;;
-*) echo "package.sh: unknown option $1 (try --help)" >&2 && exit 2 ;;
esac
build_dir=$(realpath -m "${1:-${PVGRID_BUILD_DIR:-$root/build}}")
packages=$build_dir/packages

fail() {
  echo "package.sh: $*" >&2
  exit 1
}

if [[ $mode == all ]]; then
  if [[ ! -f $build_dir/CMakeCache.txt ]]; then
    launcher=()
    if command -v ccache >/dev/null; then
      launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
    fi
    cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
  fi
  targets=(pvgrid pvgrid_core)
  if grep -q '^PVGRID_BUILD_GUI:BOOL=ON' "$build_dir/CMakeCache.txt"; then
    targets+=(pvgrid-workbench)
  fi
  cmake --build "$build_dir" --parallel "${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}" --target "${targets[@]}"
fi

if [[ $mode != check ]]; then
  [[ -f $build_dir/CPackConfig.cmake ]] || fail "$build_dir is not a configured pvgrid build"
  rm -f "$packages"/*.deb
  (cd "$build_dir" && cpack -G DEB) || fail "cpack failed"
fi

# --- the check -------------------------------------------------------------------------------
shopt -s nullglob
runtime=("$packages"/pvgrid_*.deb)
development=("$packages"/pvgrid-dev_*.deb)
((${#runtime[@]} == 1)) || fail "expected one pvgrid_*.deb in $packages, found ${#runtime[@]}"
((${#development[@]} == 1)) || fail "expected one pvgrid-dev_*.deb in $packages, found ${#development[@]}"

missing=()
expect() { # expect DEB PATH...: every PATH (relative to /) is a file in DEB
  local deb=$1 listing
  shift
  listing=$(dpkg-deb -c "$deb" | awk '{print $NF}' | sed 's|^\./||')
  for path in "$@"; do
    grep -qxF "$path" <<<"$listing" || missing+=("$(basename "$deb"): $path")
  done
}
icons=()
for size in 48 128 256; do
  icons+=("usr/share/icons/hicolor/${size}x${size}/apps/$app_id.png")
done
expect "${runtime[0]}" usr/bin/pvgrid usr/bin/pvgrid-workbench \
  "usr/share/applications/$app_id.desktop" "usr/share/metainfo/$app_id.metainfo.xml" \
  "${icons[@]}" "usr/share/icons/hicolor/scalable/apps/$app_id.svg" \
  usr/share/doc/pvgrid/README.md usr/share/doc/pvgrid/docs/packaging.md
expect "${development[0]}" usr/include/pvgrid/map/VoxelGrid.h usr/include/pvgrid/Version.h
dev_listing=$(dpkg-deb -c "${development[0]}" | awk '{print $NF}')
for name in libpvgrid_core.a cmake/pvgrid/pvgridConfig.cmake cmake/pvgrid/pvgridConfigVersion.cmake \
  cmake/pvgrid/pvgridTargets.cmake; do
  grep -q "/lib/\(.*/\)\?$name\$" <<<"$dev_listing" || missing+=("$(basename "${development[0]}"): lib/.../$name")
done
if ((${#missing[@]})); then
  printf 'package.sh: missing from the packages:\n' >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi

# dpkg-shlibdeps' dependencies: the C library, Qt (workbench), VTK and PCL at least.
depends=$(dpkg-deb -f "${runtime[0]}" Depends)
for library in libc6 libqt5widgets5 libvtk9 libpcl-common; do
  [[ $depends == *"$library"* ]] || fail "pvgrid's Depends lacks $library: $depends"
done

# Validate the desktop entry and the metainfo as packaged.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
dpkg-deb -x "${runtime[0]}" "$scratch"
desktop=$scratch/usr/share/applications/$app_id.desktop
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$desktop" || fail "desktop-file-validate rejects $app_id.desktop"
else
  # Without desktop-file-utils: the keys the launcher needs, and a program that is packaged.
  for key in Type=Application Name= Exec=pvgrid-workbench Icon=$app_id Categories=; do
    grep -q "^$key" "$desktop" || fail "$app_id.desktop lacks $key"
  done
  echo "desktop-file-validate not installed: checked the desktop entry's keys only"
fi
if command -v appstreamcli >/dev/null; then
  appstreamcli validate --no-net "$scratch/usr/share/metainfo/$app_id.metainfo.xml" >/dev/null ||
    fail "appstreamcli rejects $app_id.metainfo.xml"
fi
# The packaged (stripped) programs start and know their version.
version=$(dpkg-deb -f "${runtime[0]}" Version)
for program in pvgrid pvgrid-workbench; do
  printed=$(env -u DISPLAY QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR="$scratch" \
    "$scratch/usr/bin/$program" --version 2>/dev/null) || fail "usr/bin/$program --version failed"
  [[ $printed == *"$version"* ]] || fail "usr/bin/$program --version printed '$printed', not $version"
done

for deb in "${runtime[0]}" "${development[0]}"; do
  printf '%s: %s files, %s KiB installed\n' "$(basename "$deb")" \
    "$(dpkg-deb -c "$deb" | grep -vc '^d')" "$(dpkg-deb -f "$deb" Installed-Size)"
done
echo "Depends: $depends"
echo "packages: OK"
