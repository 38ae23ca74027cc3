#!/usr/bin/env bash
# Alpha on the process host at warp 10 and on the in-process host: both capture every waypoint
# and end within 5 m of each other; no process of the launched run is left afterwards.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
"$BIN/forehand" launch "$SRC/missions/alpha.yaml" --warp 10 --duration 800 --out "$WORK/process" -q > "$WORK/launch.txt"
"$BIN/forehand" run "$SRC/missions/alpha.yaml" --duration 800 --out "$WORK/inproc" -q > /dev/null
P="$WORK/process/summary.json"; I="$WORK/inproc/summary.json"
for s in "$P" "$I"; do
  [ "$(json "$s" 'j["vessels"]["henry"]["waypoints_captured"]')" = 16 ] || fail "$s: not every waypoint captured: $(cat "$s")"
  [ "$(json "$s" 'j["vessels"]["henry"]["laps"]')" = 3 ] || fail "$s: not 3 laps"
done
gap=$(python3 -c "
import json,math,sys
a=json.load(open('$P'))['vessels']['henry']['final']; b=json.load(open('$I'))['vessels']['henry']['final']
print(math.hypot(a['x']-b['x'], a['y']-b['y']))")
python3 -c "import sys; sys.exit(0 if $gap < 5 else 1)" || fail "final positions $gap m apart"
for pid in $(json "$P" '" ".join(str(a["pid"]) for a in j["apps"].values())'); do
  ! kill -0 "$pid" 2>/dev/null || fail "process $pid of the run is still alive"
done
[ "$(json "$P" 'j["apps_died"]')" = 0 ] || fail "an app died during the launch"
echo "both_hosts: ok (final positions $gap m apart)"
