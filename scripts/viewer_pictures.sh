#!/usr/bin/env bash
# The pictures of docs/viewer.md, taken of the viewer itself under a virtual display (Xvfb): a
# screenshot of each look and scene, and a GIF of a drag (the drag test, its frames recorded).
# Usage: scripts/viewer_pictures.sh BUILD_DIR (e.g. build/release, with the viewer built).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "$1" && pwd)
viewer=$build/examples/viewer/viewer probe=$build/examples/viewer/viewer_probe
images=$root/docs/images
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shot() {  # NAME, then viewer options: the 30th frame kept
  xvfb-run -a -s "-screen 0 1280x800x24" "$viewer" --exit-after-frames 30 \
    --screenshot "$images/viewer_$1.png" "${@:2}" >/dev/null
  echo "wrote docs/images/viewer_$1.png"
}
shot cube_points --settle 2
shot cube_skin --settle 2 --look skin
shot cloth_skin --scene cloth --settle 3 --look skin
shot cubes_skin --scene cubes --settle 0.3 --paused --look skin  # as they collide
mkdir "$work/frames"
# The drag slowed down for the recording: a frame takes ~0.2 s of wall time there, 1/30 s of physics.
HOLD=8 PAUSE=0.5 xvfb-run -a -s "-screen 0 1280x800x24" bash "$root/examples/viewer/tests/drag_test.sh" \
  "$viewer" "$probe" "$work/drag" --record "$work/frames" --look skin
# Half size, 15 fps, one palette for the whole clip: a small file that still reads.
# The first frame goes: the panel measures itself there and is not drawn.
ffmpeg -loglevel error -y -framerate 30 -start_number 1 -i "$work/frames/frame_%05d.png" \
  -vf "fps=15,scale=640:-1:flags=lanczos,split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse" \
  "$images/viewer_drag.gif"
echo "wrote docs/images/viewer_drag.gif ($(du -k "$images/viewer_drag.gif" | cut -f1) kB)"
