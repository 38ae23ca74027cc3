#!/usr/bin/env bash
# The main job: set up and build; launch the live five-vessel mission (every vessel and the
# shoreside as real process groups over LCM udpm, joined by Cyclone DDS) at warp 10; deploy from
# the shoreside CLI; show the status screen; run a while; return; shut down; print the report
# with the encounter totals. Then alpha on the in-process host.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
stamp=$(date -u +%Y%m%d-%H%M%S)
M=missions/fleet/five.yaml
echo "== five-vessel fleet, live, warp 10"
build/bin/forehand launch "$M" --warp 10 --duration 900 --out "runs/five-process-$stamp" -q > "runs/.demo-$stamp.txt" &
launcher=$!
trap 'kill -TERM $launcher 2>/dev/null || true' INT TERM
sleep 3
build/bin/forehand deploy --vessel all "$M" --timeout 10
sleep 40
build/bin/forehand status "$M"
build/bin/forehand return --vessel all "$M" --timeout 10
wait $launcher || true
cat "runs/.demo-$stamp.txt"; rm -f "runs/.demo-$stamp.txt"
echo
echo "== alpha on the in-process host"
build/bin/forehand run missions/alpha.yaml --out "runs/alpha-inprocess-$stamp"
