#!/usr/bin/env bash
# Missions that would mix are refused at launch, and what still mixes is a warning.
#  - While mission "two" runs: the same ports under another id, the same id with other ports, and
#    the same file again are each refused with exit 2, naming the bus or the DDS partition and who
#    is there; no run directory is made.
#  - A second process sending as alder's simulator makes `forehand status` warn of two senders.
#  - The collision detector killed and restarted by hand with its argv from launch.json goes on with
#    the run's totals instead of 0.
# Real processes over udpm and DDS in this test's own network namespace.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
launch_two_deployed 900
extra=()
trap 'kill -TERM "$launcher" "${extra[@]}" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$WORK"' EXIT
wait_until 30 "launch.json written" test -s "$L"
# 2.5 s: two APPCASTs of each sender (one a wall second) overlap, which is what "at once" means.
status() { "$BIN/forehand" status "$M" --listen 2.5 -v > "$WORK/status.txt" 2>&1 || true; }
surveying() { status; grep -qE "^alder +ACTIVE:SURVEYING " "$WORK/status.txt"; }
wait_until 60 "mission two running" surveying

# 1. The same ports under another id.
sed -e 's/^id: two/id: other/' "$M" > "$WORK/other_id.yaml"
capture "$BIN/forehand" launch "$WORK/other_id.yaml" --duration 60 --out "$WORK/r1" -q
want_rc 2 "same ports, another id"
grep -q "refusing to start: LCM bus of shoreside (udpm://239.255.76.67:7720?ttl=0) already carries mission 'two'" "$WORK/err" \
  || fail "same ports: $(cat "$WORK/err")"
[ ! -e "$WORK/r1" ] || fail "a refused launch made its run directory"
cp "$WORK/err" "$WORK/err1"

# 2. The same id with other ports: the DDS partition is shared.
sed -e 's/77\([0-9][0-9]\)/78\1/' "$M" > "$WORK/other_ports.yaml"
capture "$BIN/forehand" launch "$WORK/other_ports.yaml" --duration 60 --out "$WORK/r2" -q
want_rc 2 "same id, other ports"
grep -q "refusing to start: DDS domain 0, partition 'two' already carries another mission file with the id 'two'" "$WORK/err" \
  || fail "same id: $(cat "$WORK/err")"
cp "$WORK/err" "$WORK/err2"

# 3. The same file again.
capture "$BIN/forehand" launch "$M" --duration 60 --out "$WORK/r3" -q
want_rc 2 "the same mission twice"
grep -q "already carries this mission" "$WORK/err" || fail "same file: $(cat "$WORK/err")"
grep -q "vessel alder of this mission id is already running" "$WORK/err" || fail "same file, DDS: $(cat "$WORK/err")"
echo "refusals: ok"
cat "$WORK/err1" "$WORK/err2" "$WORK/err"

# 4. The collision detector restarted goes on with the run's totals.
encounters() { sed -n 's/.*Encounters: \([0-9]*\) (avg.*/\1/p' "$WORK/status.txt" | head -1; }
counted() { status; n=$(encounters); [ -n "$n" ] && [ "$n" -ge 1 ]; }
wait_until 90 "a first encounter counted" counted
before=$(encounters)
col=$(json "$L" "[p['pid'] for p in j['processes'] if p['group']=='shoreside' and p['app']=='collisions'][0]")
mapfile -t argv < <(json "$L" "'\n'.join([p['argv'] for p in j['processes'] if p['group']=='shoreside' and p['app']=='collisions'][0])")
kill -KILL "$col"
"${argv[@]}" > "$WORK/collisions2.txt" 2>&1 &
extra+=($!)
resumed() { status; grep -q "totals resumed from the run's log: $before earlier event(s)" "$WORK/status.txt"; }
wait_until 30 "the restarted detector resumed $before event(s)" resumed
# The next pass is counted on top of the earlier ones (a detector starting from 0 would say 1).
more() { status; n=$(encounters); [ -n "$n" ] && [ "$n" -gt "$before" ]; }
wait_until 60 "an encounter after the restart counted on top of $before" more
after=$(encounters)
grep -q "resumed from .*shoreside.lcmlog: $before message(s)" "$WORK/collisions2.txt" || fail "restart output: $(cat "$WORK/collisions2.txt")"
echo "restart: ok ($before encounter(s) before, $after after)"

# 5. A second sender of alder's simulator.
mapfile -t simv < <(json "$L" "'\n'.join([p['argv'] for p in j['processes'] if p['group']=='alder' and p['app']=='sim'][0])")
"${simv[@]}" > "$WORK/sim2.txt" 2>&1 &
extra+=($!)
two() { status; grep -qE "^WARNING: alder/sim: 2 senders at once" "$WORK/status.txt"; }
wait_until 30 "status warns of two senders of alder/sim" two
grep -E "^WARNING: alder/sim" "$WORK/status.txt"
echo "mission_mixing: ok"
