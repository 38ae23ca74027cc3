#!/usr/bin/env bash
# Random bytes on every channel of every bus crash no app; they are counted and shown in the
# apps' status.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
M="$SRC/missions/fleet/two.yaml"
"$BIN/forehand" launch "$M" --warp 10 --duration 300 --out "$WORK/run" -q > "$WORK/launch.txt" 2>&1 &
launcher=$!
wait_until 30 "launch.json written" test -s "$WORK/run/launch.json"
"$BIN/forehand" deploy "$M" --timeout 10 > /dev/null || fail "deploy"
"$BIN/forehand-garble" "$M" 30 7 || fail "garble tool"
sleep 3
"$BIN/forehand" status "$M" -v > "$WORK/status.txt" || fail "status"
grep -q "garbled message(s) dropped on" "$WORK/status.txt" || fail "no garbled counts in status: $(cat "$WORK/status.txt")"
kill -TERM "$launcher"; wait "$launcher" || fail "launch exit code $? (an app died?): $(cat "$WORK/launch.txt")"
[ "$(json "$WORK/run/summary.json" 'j["apps_died"]')" = 0 ] || fail "an app died"
echo "garbled: ok"; grep -c "garbled message(s) dropped" "$WORK/status.txt"
