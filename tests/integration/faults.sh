#!/usr/bin/env bash
# Kill one vessel's bridge mid-run: the shoreside marks it stale within stale_time, the vessel
# keeps driving its mission, a restarted bridge rejoins. Kill the shore bridge: the vessels
# carry on alone. The launcher reports each death at once.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
launch_two_deployed 400
wait_until 30 "launch.json written" test -s "$L"
sleep 2  # 20 mission seconds: every vessel heard by the shoreside
pid_of() { json "$L" "[p['pid'] for p in j['processes'] if p['group']=='$1' and p['app']=='$2'][0]"; }
argv_of() { json "$L" "' '.join(p['argv'] for p in j['processes'] if p['group']=='$1' and p['app']=='$2')"; }
kill -KILL "$(pid_of alder bridge)"
sleep 1.5   # 15 mission seconds > stale_time 5
"$BIN/forehand" status "$M" > "$WORK/stale.txt"
grep -q "WARNING: stale vessel: alder" "$WORK/stale.txt" || fail "alder not marked stale: $(cat "$WORK/stale.txt")"
grep -q "alder/bridge.*exited\|alder/bridge.*killed" "$WORK/launch.txt" || fail "launcher did not report the death: $(cat "$WORK/launch.txt")"
# Restart the bridge by hand with the launcher's own command line: it rejoins.
argv=$(json "$L" "' '.join(a for p in j['processes'] if p['group']=='alder' and p['app']=='bridge' for a in p['argv'])")
$argv > "$WORK/bridge2.log" 2>&1 &
bridge2=$!
sleep 2
"$BIN/forehand" status "$M" > "$WORK/rejoined.txt"
! grep -q "stale vessel: alder" "$WORK/rejoined.txt" || fail "alder still stale after restart: $(cat "$WORK/rejoined.txt")"
grep -E "^alder +ACTIVE:SURVEYING" "$WORK/rejoined.txt" > /dev/null || fail "alder not back: $(cat "$WORK/rejoined.txt")"
# Kill the shore bridge: vessels keep driving (checked in their own logs after the run).
kill -KILL "$(pid_of shoreside shore-bridge)"
sleep 3
kill -TERM "$launcher"; wait "$launcher" || true
kill -TERM "$bridge2"; wait "$bridge2" || true
S="$WORK/run/summary.json"
[ "$(json "$S" 'j["apps_died"]')" = 2 ] || fail "want 2 deaths reported: $(json "$S" 'j["apps"]')"
for v in alder birch; do
  [ "$(json "$S" "j['vessels']['$v']['final_mode']")" = "ACTIVE:SURVEYING" ] || fail "$v stopped driving"
  d=$(json "$S" "j['vessels']['$v']['distance_m']")
  python3 -c "import sys; sys.exit(0 if $d > 150 else 1)" || fail "$v drove only $d m"
done
echo "faults: ok"
