#!/usr/bin/env bash
# forehand status against the mission: with every app running it warns of nothing; after kill -9
# of one vessel's helm it names that helm (never heard by a fresh status, silent in --watch) and
# shows the vessel's mode as stale, while the other vessel stays clean. Real processes over udpm
# and DDS in this test's own namespace.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
launch_two_deployed 600
trap 'kill -TERM "$launcher" 2>/dev/null || true; wait "$launcher" 2>/dev/null || true; rm -rf "$WORK"' EXIT
wait_until 30 "launch.json written" test -s "$L"
status() { "$BIN/forehand" status "$M" --listen 1 > "$WORK/status.txt" 2>&1 || true; }
clean() { status; grep -qE "^alder +ACTIVE:SURVEYING " "$WORK/status.txt" && ! grep -q "^WARNING:" "$WORK/status.txt"; }
wait_until 60 "a status with both vessels surveying and no warning" clean
helm=$(json "$L" "[p['pid'] for p in j['processes'] if p['group']=='alder' and p['app']=='helm'][0]")
kill -KILL "$helm"
dead() { status; grep -qE "^WARNING: alder/helm: (silent for|no APPCAST heard)" "$WORK/status.txt" && grep -qE "^alder +ACTIVE:SURVEYING \(stale\)" "$WORK/status.txt"; }
deadline=$((SECONDS + 30))
until dead; do
  [ "$SECONDS" -lt "$deadline" ] || fail "not within 30 s: alder's helm reported silent and its mode stale: $(cat "$WORK/status.txt")"
done
! grep -q "^WARNING: birch/" "$WORK/status.txt" || fail "birch warned about: $(cat "$WORK/status.txt")"
grep -qE "^birch +ACTIVE:SURVEYING +[-0-9]" "$WORK/status.txt" || fail "birch's mode not plain: $(cat "$WORK/status.txt")"
echo "status_dead_apps: ok"
grep -E "^(alder|birch) |^WARNING" "$WORK/status.txt"
