#!/usr/bin/env bash
# The main job: set up and build what the demo runs; launch the live five-vessel mission (every
# vessel and the shoreside as real process groups over LCM udpm, joined by Cyclone DDS) at warp
# 10; deploy from the shoreside CLI; show the status screen; run a while; return; shut down;
# then alpha on the in-process host; end with the report of the live run and its encounters.
# Works on a fresh clone: runs/ (gitignored) is made here.
set -euo pipefail
cd "$(dirname "$0")/.."
step() { echo; echo "== [$1/7] $2"; }

step 1 "install packages and build forehand and its apps (cmake --build build --target apps; no tests or benchmarks)"
scripts/setup.sh apps
mkdir -p runs
stamp=$(date -u +%Y%m%d-%H%M%S)
M=missions/fleet/five.yaml
RUN="runs/five-process-$stamp"
OUT="runs/.demo-$stamp.txt"

step 2 "launch $M: five vessel groups + shoreside, real processes, warp 10 (run directory $RUN)"
build/bin/forehand launch "$M" --warp 10 --duration 900 --out "$RUN" -q > "$OUT" 2>&1 &
launcher=$!
# Whatever happens below, the fleet does not outlive the demo.
trap 'kill -TERM $launcher 2>/dev/null || true' EXIT INT TERM

step 3 "deploy every vessel from the shoreside (the CLI resends until each vessel acknowledges over DDS)"
build/bin/forehand deploy --vessel all "$M" --timeout 15

step 4 "let the fleet run for 40 s (400 mission seconds), then the status screen"
# The live viewer (five.yaml's shoreside.viewer block): open its address to watch, or command.
if [ -s "$RUN/viewer.json" ]; then
  echo "live viewer: $(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["address"])' "$RUN/viewer.json")"
fi
sleep 40
build/bin/forehand status "$M"

step 5 "return every vessel, then stop the launch"
build/bin/forehand return --vessel all "$M" --timeout 10
sleep 5
kill -TERM $launcher
launch_rc=0
wait $launcher || launch_rc=$?
trap - EXIT INT TERM

step 6 "alpha on the in-process host (deterministic, as fast as the CPU allows)"
build/bin/forehand run missions/alpha.yaml --out "runs/alpha-inprocess-$stamp" -q

step 7 "report of the live five-vessel run ($RUN)"
cat "$OUT"; rm -f "$OUT"
enc_rc=0
build/bin/forehand encounters "$RUN" || enc_rc=$?
# alogcd's codes: 2 (a collision) and 3 (no encounters) are results, not failures of the demo.
[ "$enc_rc" = 0 ] || [ "$enc_rc" = 2 ] || [ "$enc_rc" = 3 ] || { echo "demo: forehand encounters failed ($enc_rc)" >&2; exit 1; }
[ "$launch_rc" = 0 ] || { echo "demo: the launch failed (exit $launch_rc; an app died): see $RUN/apps/" >&2; exit 1; }
echo
echo "demo: ok - run directories $RUN and runs/alpha-inprocess-$stamp"
