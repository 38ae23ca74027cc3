#!/usr/bin/env bash
# Recorded AIS ships in the live viewer: missions/ais/lane.yaml launched (warp 10, in a network
# namespace of its own) with `forehand view` against it. The page lists each recorded ship as an
# "AIS contact" with its MMSI and no command buttons, the mission's own vessel with its four; over
# the WebSocket a command to a recorded ship is refused naming it, and "all" reaches only nelson
# (tests/integration/viewer_ais.py).
source "$(dirname "$0")/lib.sh"
command -v chromium > /dev/null || { echo "SKIP: chromium is not installed (scripts/setup.sh installs it)"; exit 77; }
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
M="$SRC/missions/ais/lane.yaml"
"$BIN/forehand" launch "$M" --warp 10 --duration 1800 --out "$WORK/run" -q > "$WORK/launch.txt" 2>&1 &
launcher=$!
wait_until 30 "the launch writes launch.json" test -s "$WORK/run/launch.json"
"$BIN/forehand" view "$M" --port 0 > "$WORK/view.txt" 2>&1 &
viewer=$!
wait_until 20 "forehand view serves the launch" grep -q " at http://" "$WORK/view.txt"
address=$(sed -n 's/.* at \(http[^ ]*\)$/\1/p' "$WORK/view.txt")
token=${address##*token=}
[ -n "$address" ] && [ "$token" != "$address" ] || fail "no address with a token: $(cat "$WORK/view.txt")"
python3 "$SRC/tests/integration/viewer_ais.py" "$WORK" "$address" "$token" || fail "AIS contacts in the viewer"
kill -TERM "$viewer"; wait "$viewer" || true
"$BIN/forehand" stop "$M" > /dev/null || true
wait "$launcher" || true
echo "viewer_ais: ok"
