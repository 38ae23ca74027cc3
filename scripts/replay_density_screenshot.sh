#!/usr/bin/env bash
# The README's picture of the replay page's density layer: missions/ais/lane.yaml run on the
# in-process host, `forehand replay --density` of the run's own node reports (nelson and the
# recorded ships it met), and headless Chromium's screenshot of the page.
#   scripts/replay_density_screenshot.sh [OUT.png] [MISSION_SECONDS] [CELL_M] [AT_S]
#   defaults: docs/replay_density_lane.png, 900 s, 10 m cells, the page at mission time 450 s
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/replay_density_lane.png}
duration=${2:-900}
cell=${3:-10}
at=${4:-450}
scripts/setup.sh forehand > /dev/null
work=$(mktemp -d -p "${TMPDIR:-/tmp}" density_shot.XXXX)
trap 'rm -rf "$work"' EXIT
build/bin/forehand run missions/ais/lane.yaml --duration "$duration" --out "$work/run" -q > /dev/null
build/bin/forehand replay "$work/run" --density --cell "$cell" -o "$work/replay.html"
python3 - "$work" "$out" "$at" <<'PY'
import os, sys, time
sys.path.insert(0, os.path.join(os.getcwd(), "tests", "integration"))
from webclient import Browser
work, out, at = sys.argv[1], sys.argv[2], float(sys.argv[3])
b = Browser(work, width=1500, height=1000)
try:
    b.navigate(f"file://{os.path.join(work, 'replay.html')}#t={at}")
    b.wait_for("document.body.dataset.ready === '1'", what="the page's script")
    # Two minutes of trail, so the layer under the tracks shows; zoomed in on the lane's middle.
    b.evaluate("(() => { const s = document.getElementById('trail'); s.value = '120'; s.dispatchEvent(new Event('change')); })()")
    r = b.evaluate("(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return [r.left + r.width / 2, r.top + r.height / 2]; })()")
    b.call("Input.dispatchMouseEvent", type="mouseWheel", x=r[0], y=r[1], deltaX=0, deltaY=-400)
    b.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    b.screenshot(out)
    note = b.evaluate("document.getElementById('densitynote').textContent")
    print(f"replay_density_screenshot: {out} at mission time {at:.0f} s ({time.strftime('%Y-%m-%d', time.gmtime())}): {note}")
finally:
    b.close()
PY
