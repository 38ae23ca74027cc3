#!/usr/bin/env bash
# forehand poke and forehand reset against a launched vessel (real processes, udpm, DDS): a poked
# heading is acknowledged with what changed and the vessel turns to it; a bad update is refused
# with the mission file's reason and changes nothing; RESET puts the vessel where it is told.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
M="$SRC/tests/integration/fixtures/poked.yaml"
"$BIN/forehand" launch "$M" --warp 10 --duration 300 --out "$WORK/run" -q > /dev/null &
launcher=$!
trap 'kill -TERM "$launcher" 2>/dev/null || true; wait "$launcher" 2>/dev/null || true; rm -rf "$WORK"' EXIT
# henry's row, "henry MODE X Y HDG SPD AGE", counted from its end (a stale MODE has two words).
field() { "$BIN/forehand" status "$M" --listen 0.5 --vessels 2>/dev/null | awk -v c="$1" '$1 == "henry" { print $(NF - 7 + c) }'; }
near() { python3 -c "import sys; sys.exit(0 if abs(float('${1:-nan}') - $2) <= $3 else 1)" 2>/dev/null; }
heading_near() { near "$(field 5)" "$1" 3; }
wait_until 60 "henry holding heading 90" heading_near 90

"$BIN/forehand" poke "$M" --vessel henry helm.behaviors.const_hdg.heading=180 > "$WORK/poke.txt" || fail "poke: $(cat "$WORK/poke.txt")"
grep -q "henry: acknowledged POKE, mode ACTIVE:SURVEYING (helm: const_hdg.heading: 90 -> 180)" "$WORK/poke.txt" || fail "poke ack: $(cat "$WORK/poke.txt")"
wait_until 30 "henry turned to 180" heading_near 180

set +e
"$BIN/forehand" poke "$M" --vessel henry helm.behaviors.const_spd.speed=1 helm.behaviors.const_hdg.heading=400 > "$WORK/bad.txt"; rc=$?
set -e
[ "$rc" = 1 ] || fail "bad poke: exit $rc, want 1: $(cat "$WORK/bad.txt")"
grep -q "henry: rejected POKE, mode ACTIVE:SURVEYING (helm: vessels\[0\].helm.behaviors\[0\].heading: " "$WORK/bad.txt" || fail "bad poke reason: $(cat "$WORK/bad.txt")"
sleep 1
near "$(field 6)" 2 0.3 || fail "the refused poke changed the speed: $(field 6)"

"$BIN/forehand" reset "$M" --vessel henry x=500 y=-300 > "$WORK/reset.txt" || fail "reset: $(cat "$WORK/reset.txt")"
grep -q "henry: acknowledged RESET, mode ACTIVE:SURVEYING (sim: reset from x=" "$WORK/reset.txt" || fail "reset ack: $(cat "$WORK/reset.txt")"
# It goes on at 2 m/s (20 m a wall second at warp 10) from there; before, it was near (80, -60).
at_reset() { near "$(field 3)" 500 100 && near "$(field 4)" -300 100; }
wait_until 20 "henry near (500, -300) after the reset" at_reset
set +e; "$BIN/forehand" reset "$M" --vessel henry z=1 > "$WORK/badreset.txt"; rc=$?; set -e
[ "$rc" = 1 ] && grep -q "unknown reset field 'z'; allowed: x, y, heading, speed" "$WORK/badreset.txt" || fail "bad reset: exit $rc: $(cat "$WORK/badreset.txt")"
echo "poke: ok"
cat "$WORK/poke.txt" "$WORK/reset.txt"
