#!/usr/bin/env bash
# Fails when a layer includes headers of a layer it must not know: core/ has no Qt and no VTK,
# widgets/scene/ has no Qt, app/cli/ has no Qt Widgets. (The build also enforces this through
# include directories; this check names the offending lines.)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
status=0
check() {
  local what=$1 pattern=$2; shift 2
  local hits
  hits=$(grep -rnE "$pattern" "$@" 2>/dev/null || true)
  if [[ -n $hits ]]; then
    echo "$what:" >&2
    echo "$hits" >&2
    status=1
  fi
}
check "core/ must not include Qt or VTK" '#include *[<"](Q[A-Za-z]|QVTK|vtk)' core
check "widgets/scene/ must not include Qt" '#include *[<"](Q[A-Za-z]|QVTK)' widgets/scene
check "app/cli/ must not include Qt" '#include *[<"](Q[A-Za-z]|QVTK)' app/cli
[[ $status -eq 0 ]] && echo "layers: clean"
exit $status
