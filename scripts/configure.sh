#!/usr/bin/env bash
# Configures CMake preset $1 (its build directory is build/$1). A directory configured before
# the presets named Ninja (with Unix Makefiles) is configured afresh: CMake refuses to switch a
# build directory's generator in place.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache="$root/build/$1/CMakeCache.txt"
fresh=()
if [ -f "$cache" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$cache"; then
  fresh=(--fresh)
fi
cmake -S "$root" --preset "$1" "${fresh[@]}" >/dev/null
