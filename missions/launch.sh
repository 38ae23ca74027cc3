#!/usr/bin/env bash
# MOOS-style launcher: ./launch.sh MISSION.yaml [warp]   (default warp 10)
# Starts every group of the mission and deploys all vessels; Ctrl-C stops everything.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bin="$(cd "$here" && git rev-parse --show-toplevel)/build/bin"
mission="$here/${1:?usage: launch.sh MISSION.yaml [warp]}"
warp="${2:-10}"
"$bin/forehand" launch "$mission" --warp "$warp" --duration 100000 &
launcher=$!
trap 'kill -TERM $launcher 2>/dev/null; wait $launcher' INT TERM
sleep 2
"$bin/forehand" deploy --vessel all "$mission"
wait $launcher
