#!/usr/bin/env bash
# MOOS-style: ./launch.sh [warp] [MISSION.yaml]   (defaults: warp 10, batch6_density.yaml); Ctrl-C stops all.
here="$(cd "$(dirname "$0")" && pwd)"
exec "$here/../../scripts/launch_mission.sh" "$here/${2:-batch6_density.yaml}" "${1:-10}"
