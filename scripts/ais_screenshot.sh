#!/usr/bin/env bash
# The README's screenshot of ownship among recorded ships: missions/ais/lane.yaml launched at its
# mission warp (10) in a network namespace of its own, a viewer started by `forehand view` against
# it, and headless Chromium's picture of the page once nelson has met the recorded traffic.
#   scripts/ais_screenshot.sh [OUT.png] [MISSION_SECONDS]   default docs/ais_viewer_lane.png, 240 s
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh
source scripts/lib/view_launch.sh
out=${1:-docs/ais_viewer_lane.png}
at=${2:-240}
work=$(mktemp -d -p "${TMPDIR:-/tmp}" ais_shot.XXXX)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT
export FOREHAND_STATE_DIR="$work/state"
M=missions/ais/lane.yaml
build/bin/forehand launch "$M" --duration 1800 --out "$work/run" -q &
view_launch ais_screenshot "$M" "$work"
python3 - "$work" "$address" "$out" "$at" "$wall0" <<'PY'
import os, sys, time
sys.path.insert(0, os.path.join(os.getcwd(), "tests", "integration"))
from webclient import Browser
work, address, out, at, wall0 = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
warp = 10
b = Browser(work, width=1500, height=1000)
try:
    b.navigate(address)
    b.wait_for("document.querySelectorAll('#fleet li[data-vessel]').length >= 4", what="nelson and recorded ships", timeout=60)
    time.sleep(max(0.0, wall0 + at / warp - time.time()))
    time.sleep(1.2)
    b.screenshot(out)
    n = b.evaluate("document.querySelectorAll('#fleet li[data-vessel]').length")
    print(f"ais_screenshot: {out} at mission time {(time.time() - wall0) * warp:.0f} s, {n} vessels listed ({time.strftime('%Y-%m-%d', time.gmtime())})")
finally:
    b.close()
PY
build/bin/forehand stop "$M" > /dev/null || true
