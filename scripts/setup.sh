#!/usr/bin/env bash
# Installs the Debian packages pointmass needs to build, test, render and plot.
# Idempotent: packages already present are skipped, and apt is not touched at all then.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  ninja-build                      # the CMake presets' generator
  libeigen3-dev                    # vectors and matrices (the library's only dependency)
  libgtest-dev                     # tests
  libbenchmark-dev                 # speed benchmarks
  libcli11-dev                     # example command lines
  libosmesa6-dev libpng-dev        # off-screen rendering of the examples to PNG
  libglfw3-dev libimgui-dev        # the interactive viewer: its window and its panel
  xvfb xauth xdotool               # the viewer's test: a virtual display, a mouse driven by script
  libboost-dev libbullet-dev       # peers measured by the speed benchmark
  python3-matplotlib               # plots of the benchmarks (runs with /usr/bin/python3)
  clang-format                     # the format check of CI (scripts/check_format.sh)
  clang-14 libclang-rt-14-dev      # libFuzzer, ASan and UBSan of the fuzz harness (scripts/fuzz.sh)
  clang                            # clang++: the strict-flags build (preset clang), determinism
  ffmpeg                           # MP4 and GIF from --frames sequences
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
