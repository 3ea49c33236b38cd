#!/usr/bin/env bash
# Installs what the build needs, builds the interactive viewer and opens it (docs/viewer.md).
# Extra arguments go to the program (--help lists them). Needs a display: without one it says so
# and exits 1 (scripts/render_jelly_cube.sh renders the same scenes to PNG instead).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/configure.sh" release
cmake --build "$root/build/release" --target viewer -j"$(nproc)"
"$root/build/release/examples/viewer/viewer" "$@"
