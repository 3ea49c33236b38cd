#!/usr/bin/env bash
# Checks (never rewrites) that every C++ file of the repository is as .clang-format lays it out.
# To fix: clang-format -i <file>. Exits non-zero and lists the files that differ.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${files[@]}"
echo "format: ${#files[@]} files as .clang-format lays them out"
