#!/usr/bin/env bash
# The viewer as a person uses it, under a virtual X display (run by xvfb-run): press the cube's
# top corner, drag it up and to the right, hold, look, release, quit. Checks what the viewer
# prints (the grabbed point followed the mouse) and what the screenshots show (the cube and the
# grab where the mouse took them, with viewer_probe). Usage: drag_test.sh VIEWER PROBE OUTDIR
# [VIEWER OPTIONS...]; with --record DIR (scripts/viewer_pictures.sh) the frames are kept, and
# HOLD (seconds, default 3) sets how long the drag is held, PAUSE (default 0.1) the time between
# two of its moves.
set -euo pipefail
viewer=$1 probe=$2 out=$3
shift 3
hold=${HOLD:-3} pause=${PAUSE:-0.1}
mkdir -p "$out"
log="$out/viewer.log"
rm -f "$log" "$out"/shot.png "$out"/before.png "$out"/drag.png

fail() { echo "drag_test: FAILED: $*"; echo "--- viewer log:"; cat "$log" || true; exit 1; }
# Waits up to 60 s for a line matching $1 in the log; prints the last match.
await() {
  for _ in $(seq 600); do
    if grep -q "$1" "$log" 2>/dev/null; then grep "$1" "$log" | tail -1; return 0; fi
    kill -0 "$pid" 2>/dev/null || fail "the viewer exited while waiting for \"$1\""
    sleep 0.1
  done
  fail "no \"$1\" within 60 s"
}
numbers() { grep -o -- '-\?[0-9][0-9.]*' <<<"$1" | tr '\n' ' '; }
# F2, then waits for the screenshot and keeps it as $out/$1.png.
shoot() {
  local before
  before=$(grep -c '^wrote' "$log" || true)
  xdotool key F2
  for _ in $(seq 600); do
    [ "$(grep -c '^wrote' "$log" || true)" -gt "$before" ] && cp "$out/shot.png" "$out/$1.png" && return 0
    sleep 0.1
  done
  fail "no screenshot within 60 s"
}

# The cube comes to rest on the floor first; point 124 is its top corner nearest the camera
# (sceny::NaroznikGornyKostki(5)).
corner=124
"$viewer" --settle 3 --print-point $corner --screenshot "$out/shot.png" "$@" >"$log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
read -r _ x0 y0 <<<"$(numbers "$(await "^point $corner at pixel")")"
window=$(xdotool search --sync --name "pointmass viewer" | head -1)
shoot before

# Press on the corner, drag it 150 px right and 100 px up in 20 moves, hold.
xdotool mousemove --window "$window" "$x0" "$y0"
sleep 0.3
xdotool mousedown 1
read -r grabbed _ _ <<<"$(numbers "$(await "^grab point")")"
[ "$grabbed" = "$corner" ] || fail "the press on point $corner's pixel grabbed point $grabbed"
x1=$((x0 + 150)) y1=$((y0 - 100))
for i in $(seq 1 20); do
  xdotool mousemove --window "$window" $((x0 + 15 * i / 2)) $((y0 - 5 * i))
  sleep "$pause"
done
sleep "$hold"
xdotool key p
state=$(await "^state (key)")
shoot drag
xdotool mouseup 1
await "^state (release)" >/dev/null
xdotool key Escape
wait "$pid" || fail "the viewer exited with status $?"
trap - EXIT
echo "$state"

# state (key): t = T s, point P at (X, Y, Z) m, pixel (PX, PY), target pixel (TX, TY), mouse (MX, MY)
read -r t point _ _ _ px py tx ty mx my <<<"$(numbers "$state")"
[ "$point" = "$corner" ] || fail "point $corner is not held after the drag"
close() { local dx=$(($1 - $3)) dy=$(($2 - $4)); [ $((dx * dx + dy * dy)) -le $(($5 * $5)) ]; }
close "$mx" "$my" "$x1" "$y1" 2 || fail "the mouse is at ($mx, $my), not ($x1, $y1)"
close "$tx" "$ty" "$mx" "$my" 2 || fail "the grab target ($tx, $ty) is not under the mouse"
# The corner hangs from the grab spring a little below its target (the weight of the cube).
close "$px" "$py" "$mx" "$my" 40 || fail "point $corner at ($px, $py) did not follow the mouse"
close "$px" "$py" "$x0" "$y0" 120 && fail "point $corner moved only to ($px, $py) from ($x0, $y0)"

# The screenshots: before the drag, no grab anywhere near and no cube where the mouse went; after
# it, the grab's orange and the cube's green there.
read -r g_before c_before _ <<<"$(numbers "$("$probe" "$out/before.png" "$px" "$py" 40)")"
read -r g_after c_after total <<<"$(numbers "$("$probe" "$out/drag.png" "$px" "$py" 40)")"
echo "screenshots around the drag's end: before grab $g_before cube $c_before," \
  "after grab $g_after cube $c_after (of $total pixels)"
[ "$g_before" -eq 0 ] && [ "$c_before" -lt $((total / 50)) ] ||
  fail "the cube is already at the drag's end before the drag"
[ "$g_after" -gt $((total / 50)) ] || fail "no grab drawn where the corner was dragged"
[ "$c_after" -gt $((total / 20)) ] || fail "no cube drawn where the corner was dragged"
echo "drag_test: passed"
