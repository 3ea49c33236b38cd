#!/usr/bin/env bash
# The determinism mode's promise (docs/determinism.md): tests/determinism/hash_scene.cpp, a game's
# build consuming pointmass with POINTMASS_DETERMINISTIC=ON, is built with -O2, -O2 -mavx2 -mfma
# and -O3 -march=native (and, when clang++ is installed, with clang at -O2 and -O3 -march=native);
# every build must print the same state hashes (1000 steps of each algorithm, implicit Euler 100,
# double and float, one and two threads). Exits non-zero on any difference. The same three GCC builds without the
# mode are shown beside them: they differ, which is why the mode exists (informational only, so
# CI leaves them out: DETERMINISM_INFORMATIONAL=0).
#
#   [DETERMINISM_INFORMATIONAL=0] [DETERMINISM_QUICK=1] bash scripts/determinism.sh [build folder,
#   default build/determinism]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=$(realpath -m "${1:-$root/build/determinism}")
mkdir -p "$out"
start=$SECONDS

# name|compiler|flags|mode; -mavx2 -mfma only where this CPU runs AVX2 and FMA. DETERMINISM_QUICK=1
# (CI) keeps the two builds furthest apart: GCC -O2 (SSE2) and clang -O3 -march=native (AVX2 and
# FMA where the CPU has them, another compiler and optimiser).
builds=("gcc-O2|g++|-O2")
if [ "${DETERMINISM_QUICK:-0}" != 1 ]; then
  if grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo; then
    builds+=("gcc-O2-avx2-fma|g++|-O2 -mavx2 -mfma")
  else
    echo "determinism: this CPU has no AVX2/FMA: the -O2 -mavx2 -mfma build is left out"
  fi
  builds+=("gcc-O3-native|g++|-O3 -march=native")
fi
compared=("${builds[@]/%/|ON}")
informational=()
[ "${DETERMINISM_INFORMATIONAL:-1}" = 0 ] || informational=("${builds[@]/%/|OFF}")
if command -v clang++ >/dev/null; then
  [ "${DETERMINISM_QUICK:-0}" = 1 ] || compared+=("clang-O2|clang++|-O2|ON")
  compared+=("clang-O3-native|clang++|-O3 -march=native|ON")
fi

echo "== determinism: hash_scene built ${#compared[@]} ways with POINTMASS_DETERMINISTIC=ON and" \
  "${#informational[@]} without, in $out"

# Configures, builds and runs one; its output goes to $out/<name>-<mode>.txt.
run() {
  IFS='|' read -r name compiler flags mode <<<"$1"
  local dir="$out/$name-$mode"
  CXX=$compiler cmake -S "$root/tests/determinism" -B "$dir" -DCMAKE_BUILD_TYPE= \
    -DCMAKE_CXX_FLAGS="$flags" -DPOINTMASS_DETERMINISTIC="$mode" >"$dir.log" 2>&1 &&
    cmake --build "$dir" >>"$dir.log" 2>&1 &&
    "$dir/hash_scene" >"$dir.txt" 2>>"$dir.log" ||
    { echo "determinism: $name with the mode $mode failed (see $dir.log)"; return 1; }
}
export -f run
export root out
jobs=$(nproc)
printf '%s\n' "${compared[@]}" "${informational[@]}" | xargs -P "$jobs" -I{} bash -c 'run "$1"' _ {}

# Prints the builds' hashes side by side; returns the number of lines on which they differ.
table() {
  local files=() header="scene scalar after steps"
  for b in "$@"; do
    IFS='|' read -r name _ _ mode <<<"$b"
    files+=("$out/$name-$mode.txt")
    header+=" $name"
  done
  echo "$header"
  paste -d' ' "${files[@]}" | grep -v '^#' | awk -v n=$# '{
    line = $1 " " $2 " " $3 " " $4; same = 1
    for (b = 0; b < n; ++b) { line = line " " $(5 + 5 * b); if ($(5 + 5 * b) != $5) same = 0 }
    print line (same ? "" : "   <- differ"); diff += !same
  } END { exit diff > 255 ? 255 : diff }'
}

set +e
off=0
if [ ${#informational[@]} -gt 0 ]; then
  echo "== determinism: without the mode (informational: these are expected to differ)"
  table "${informational[@]}"
  off=$?
fi
echo "== determinism: POINTMASS_DETERMINISTIC=ON (must be equal)"
table "${compared[@]}"
on=$?
set -e
lines=$(grep -vc '^#' "$out/gcc-O2-ON.txt")
if [ ${#informational[@]} -gt 0 ]; then
  echo "determinism: without the mode $off of $lines hashes differ between the builds"
fi
echo "determinism: with the mode $on of $lines differ across ${#compared[@]} builds" \
  "($((SECONDS - start)) s)"
if [ "$on" -ne 0 ]; then
  echo "determinism: FAILED: the mode's builds disagree"
  exit 1
fi
echo "determinism: the same bits from every build"
