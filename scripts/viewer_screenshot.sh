#!/usr/bin/env bash
# The README's screenshot of the live viewer: thesis batch 6 (density group) launched at warp 15
# (its mission warp) in a network namespace of its own, a viewer started by `forehand view`
# against it, and headless Chromium's picture of the page once ownship has reached the lane.
#   scripts/viewer_screenshot.sh [OUT.png] [MISSION_SECONDS]   default docs/viewer_batch6.png, 420 s
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh
source scripts/lib/view_launch.sh
out=${1:-docs/viewer_batch6.png}
at=${2:-420}
work=$(mktemp -d -p "${TMPDIR:-/tmp}" viewer_shot.XXXX)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT
export FOREHAND_STATE_DIR="$work/state"
M=missions/thesis/batch6_density.yaml
build/bin/forehand launch "$M" --duration 3000 --out "$work/run" -q &
build/bin/forehand deploy "$M" --timeout 10 > /dev/null
view_launch viewer_screenshot "$M" "$work"
python3 - "$work" "$address" "$out" "$at" "$wall0" <<'EOF'
import os, sys, time
sys.path.insert(0, os.path.join(os.getcwd(), "tests", "integration"))
from webclient import Browser
work, address, out, at, wall0 = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
warp = 15
b = Browser(work, width=1500, height=1000)
try:
    b.navigate(address)
    b.wait_for("document.querySelectorAll('#fleet li[data-vessel]').length === 5", what="five vessels")
    time.sleep(max(0.0, wall0 + at / warp - time.time()))
    b.wait_for("!!document.querySelector('#casts span[data-cast=\"nelson/helm\"]')", what="nelson's helm appcast")
    b.click_selector('#casts span[data-cast="nelson/helm"]')  # its appcast pane open, as a user would
    b.evaluate("document.querySelector('aside').scrollTop = 0")  # the Fleet panel back in sight
    time.sleep(1.2)
    b.screenshot(out)
    print(f"viewer_screenshot: {out} at mission time {(time.time() - wall0) * warp:.0f} s ({time.strftime('%Y-%m-%d', time.gmtime())})")
finally:
    b.close()
EOF
build/bin/forehand stop "$M" > /dev/null || true
