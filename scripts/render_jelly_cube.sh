#!/usr/bin/env bash
# The main job: installs what the build needs, builds the jelly-cube example and renders
# jelly_cube.png into the current directory. Extra arguments go to the program (--help lists them).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/configure.sh" release
cmake --build "$root/build/release" --target jelly_cube -j"$(nproc)"
"$root/build/release/examples/jelly_cube/jelly_cube" "$@"
