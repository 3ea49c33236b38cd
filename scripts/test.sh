#!/usr/bin/env bash
# Installs what the build needs, builds everything with warnings as errors and runs every test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
cd "$root"
bash scripts/configure.sh ci
cmake --build --preset ci -j"$(nproc)"
ctest --preset ci -j"$(nproc)"
