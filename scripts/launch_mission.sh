#!/usr/bin/env bash
# MOOS-style launch of one mission: scripts/launch_mission.sh MISSION.yaml [warp]  (default 10)
# Starts every group of the mission and deploys all vessels; Ctrl-C stops everything.
set -euo pipefail
bin="$(cd "$(dirname "$0")/.." && pwd)/build/bin"
mission="${1:?usage: launch.sh MISSION.yaml [warp]}"
warp="${2:-10}"
"$bin/forehand" launch "$mission" --warp "$warp" --duration 100000 &
launcher=$!
trap 'kill -TERM $launcher 2>/dev/null; wait $launcher' INT TERM
# deploy resends until every vessel acknowledges; a vessel that does not is reported, and the
# launch goes on (set -e must not leave the launcher running without this script).
"$bin/forehand" deploy --vessel all "$mission" --timeout 15 || echo "launch_mission: not every vessel acknowledged DEPLOY" >&2
wait $launcher
