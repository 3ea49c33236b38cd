#!/usr/bin/env bash
# Regenerates the results in docs/performance.md and docs/images/performance.png (issue 5):
#   bench/speed/regenerate.sh [build-dir]        (default /tmp/build-speed; about 25 minutes)
# Builds the benchmark in Release, runs it, then the 10^7-point check (--huge-only), then plots
# and splices (a failing verification stops it: set -e with pipefail, through the tee).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-/tmp/build-speed}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPOINTMASS_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target pointmass_speed -j2
log="$build/speed_log.txt"
{ echo "uptime: $(uptime)"; "$build/bench/speed/pointmass_speed" --csv="$build/speed.csv" \
    --markdown="$build/speed_results.md"; "$build/bench/speed/pointmass_speed" --huge-only; } 2>&1 | tee "$log"
cp "$build/speed.csv" "$root/docs/performance.csv"
/usr/bin/python3 "$root/bench/speed/plot.py" "$build/speed.csv" "$build/speed_results.md" "$log" \
  "$root/docs/performance.md" "$root/docs/images/performance.png"
