#!/usr/bin/env bash
# forehand deploy over real LCM udpm: the launched vessel acknowledges and drives; unknown
# vessels are a usage error; a vessel that is not running is reported missing (exit 1).
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
M="$SRC/tests/integration/fixtures/parked.yaml"
set +e; "$BIN/forehand" deploy --vessel henry "$M" --timeout 1 > "$WORK/none.txt"; rc=$?; set -e
[ "$rc" = 1 ] || fail "deploy with nothing launched: exit $rc, want 1"
"$BIN/forehand" launch "$M" --warp 10 --duration 300 --out "$WORK/run" -q > /dev/null &
launcher=$!
# Deploy once henry's helm is up and parked (its node report says PARK), so the mode timeline
# starts where a user sees it start.
parked() { "$BIN/forehand" status "$M" --listen 0.5 > "$WORK/status.txt" 2>&1 || true; grep -qE "^henry +PARK" "$WORK/status.txt"; }
wait_until 60 "henry up and parked" parked
"$BIN/forehand" deploy --vessel henry "$M" > "$WORK/deploy.txt" || fail "deploy: $(cat "$WORK/deploy.txt")"
grep -q "henry: acknowledged DEPLOY, mode ACTIVE:SURVEYING" "$WORK/deploy.txt" || fail "no ack: $(cat "$WORK/deploy.txt")"
set +e; "$BIN/forehand" deploy --vessel nobody "$M" 2> /dev/null; rc=$?; set -e
[ "$rc" = 2 ] || fail "unknown vessel: exit $rc, want 2"
sleep 6
"$BIN/forehand" return --vessel all "$M" > "$WORK/return.txt" || fail "return: $(cat "$WORK/return.txt")"
grep -q "1/1 acknowledged" "$WORK/return.txt" || fail "return not acknowledged"
# The acknowledgement comes at once; the new mode with the helm's next state: stop after that.
returning() { "$BIN/forehand" status "$M" --listen 0.5 > "$WORK/status.txt" 2>&1 || true; grep -qE "^henry +ACTIVE:RETURNING" "$WORK/status.txt"; }
wait_until 30 "henry returning" returning
kill -TERM "$launcher"; wait "$launcher" || true
S="$WORK/run/summary.json"
[ -f "$S" ] || fail "no summary after SIGTERM"
modes=$(json "$S" '" ".join(m[1] for m in j["vessels"]["henry"]["modes"])')
echo "$modes" | grep -q "PARK ACTIVE:SURVEYING ACTIVE:RETURNING" || fail "mode timeline: $modes"
python3 -c "import sys; sys.exit(0 if $(json "$S" 'j["vessels"]["henry"]["distance_m"]') > 20 else 1)" || fail "henry did not move"
echo "commands: ok ($modes)"
