#!/usr/bin/env bash
# The live five-vessel mission: real processes, real LCM udpm, real Cyclone DDS on loopback.
# Launch at warp 10, deploy from the shoreside CLI (all five acknowledge over DDS), all five
# move, status lists all five, encounter events reach the shoreside log, return turns them
# home, and after shutdown no process of the run is left.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
M="$SRC/missions/fleet/five.yaml"
"$BIN/forehand" launch "$M" --warp 10 --duration 600 --out "$WORK/run" -q > "$WORK/launch.txt" 2>&1 &
launcher=$!
# Deploy at once, as the demo and missions/fleet/launch.sh do: the deploy's COMMANDs reach the
# shoreside bus while the launch is still checking it for other missions, and must not stop it.
"$BIN/forehand" deploy --vessel all "$M" --timeout 10 > "$WORK/deploy.txt" || fail "deploy: $(cat "$WORK/deploy.txt")"
grep -q "5/5 acknowledged" "$WORK/deploy.txt" || fail "deploy: $(cat "$WORK/deploy.txt")"
sleep 22
"$BIN/forehand" status "$M" > "$WORK/status.txt" || fail "status: $(cat "$WORK/status.txt")"
for v in nelson abe ben cal deb; do
  grep -E "^$v +ACTIVE:SURVEYING" "$WORK/status.txt" > /dev/null || fail "status does not list $v surveying: $(cat "$WORK/status.txt")"
done
grep -q "shoreside/collisions" "$WORK/status.txt" || fail "status has no shoreside apps"
"$BIN/forehand" return --vessel all "$M" --timeout 10 > "$WORK/return.txt" || fail "return: $(cat "$WORK/return.txt")"
grep -q "5/5 acknowledged" "$WORK/return.txt" || fail "return: $(cat "$WORK/return.txt")"
sleep 5
kill -TERM "$launcher"; wait "$launcher" || true
S="$WORK/run/summary.json"
[ -f "$S" ] || fail "no summary: $(cat "$WORK/launch.txt")"
for v in nelson abe ben cal deb; do
  d=$(json "$S" "j['vessels']['$v']['distance_m']")
  python3 -c "import sys; sys.exit(0 if $d > 20 else 1)" || fail "$v did not move ($d m)"
  json "$S" "' '.join(m[1] for m in j['vessels']['$v']['modes'])" | grep -q "ACTIVE:RETURNING" || fail "$v never returned"
done
n=$(json "$S" "j['encounters']['encounters']")
[ "$n" -gt 0 ] || fail "no encounter events in the shoreside log"
for pid in $(json "$S" '" ".join(str(a["pid"]) for a in j["apps"].values())'); do
  ! kill -0 "$pid" 2>/dev/null || fail "process $pid of the run is still alive"
done
[ "$(json "$S" 'j["apps_died"]')" = 0 ] || fail "an app died: $(cat "$WORK/launch.txt")"
echo "fleet: ok ($n encounters; status:)"; cat "$WORK/status.txt"
