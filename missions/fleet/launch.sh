#!/usr/bin/env bash
# MOOS-style launcher: ./launch.sh [warp] [mission.yaml]   (default warp 10, five.yaml)
# Starts every group of the mission, deploys all vessels, runs until Ctrl-C.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$(cd "$here" && git rev-parse --show-toplevel)/build/bin"
warp="${1:-10}"
mission="$here/${2:-five.yaml}"
"$bin/forehand" launch "$mission" --warp "$warp" --duration 100000 &
launcher=$!
trap 'kill -TERM $launcher 2>/dev/null; wait $launcher' INT TERM
sleep 2
"$bin/forehand" deploy --vessel all "$mission"
wait $launcher
