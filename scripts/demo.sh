#!/usr/bin/env bash
# The main job: set up, build, and run the alpha mission on the in-process host, then on the
# process host at warp 10, and print both reports.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
stamp=$(date -u +%Y%m%d-%H%M%S)
echo "== alpha on the in-process host"
build/bin/forehand run missions/alpha.yaml --out "runs/alpha-inprocess-$stamp"
echo
echo "== alpha on the process host (real processes over LCM udpm, warp 20)"
build/bin/forehand launch missions/alpha.yaml --warp 20 --duration 900 --out "runs/alpha-process-$stamp"
