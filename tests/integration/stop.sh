#!/usr/bin/env bash
# forehand stop ends a launch from its launch.json, by run directory or by mission file: the
# launcher stops every process and writes summary.json; exit 0. Nothing running: exit 3. Not a
# run directory: exit 2.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
M="$SRC/missions/fleet/two.yaml"
pids_of() { json "$1" "' '.join(str(p['pid']) for p in j['processes'])"; }
start() {  # start RUN_DIR: launches the mission in the background, waits until all its processes run
  "$BIN/forehand" launch "$M" --warp 10 --duration 600 --out "$1" -q > "$1.txt" 2>&1 &
  launcher=$!
  wait_until 20 "launch.json of $1" test -f "$1/launch.json"
  # shellcheck disable=SC2086
  wait_until 10 "every process of $1 running" all_alive $(pids_of "$1/launch.json")
}
expect_rc() {  # expect_rc RC CMD...: runs CMD (output to $WORK/out.txt), checks its exit code
  local want=$1; shift
  set +e; "$@" > "$WORK/out.txt" 2>&1; local rc=$?; set -e
  [ "$rc" = "$want" ] || fail "$*: exit $rc, want $want: $(cat "$WORK/out.txt")"
}

start "$WORK/run1"
expect_rc 0 "$BIN/forehand" stop "$WORK/run1"
grep -q "stopped: launcher and .* processes ended; summary.json written" "$WORK/out.txt" || fail "stop message: $(cat "$WORK/out.txt")"
! alive "$launcher" || fail "launcher still running after stop"
# shellcheck disable=SC2086
none_alive $(pids_of "$WORK/run1/launch.json") || fail "a process of run1 survived stop"
[ -f "$WORK/run1/summary.json" ] || fail "no summary.json after stop"
wait "$launcher" || true
echo "  ok: $(tail -1 "$WORK/out.txt")"

start "$WORK/run2"
expect_rc 0 "$BIN/forehand" stop "$M"
grep -q "run2: stopped" "$WORK/out.txt" || fail "stop by mission did not stop run2: $(cat "$WORK/out.txt")"
# shellcheck disable=SC2086
none_alive $(pids_of "$WORK/run2/launch.json") || fail "a process of run2 survived stop"
wait "$launcher" || true
echo "  ok: stop by mission file: $(tail -1 "$WORK/out.txt")"

expect_rc 3 "$BIN/forehand" stop "$M"
grep -q "no running launch of mission 'two'" "$WORK/out.txt" || fail "nothing running: $(cat "$WORK/out.txt")"
expect_rc 3 "$BIN/forehand" stop "$WORK/run1"
grep -q "not running" "$WORK/out.txt" || fail "finished run: $(cat "$WORK/out.txt")"
mkdir -p "$WORK/empty"
expect_rc 2 "$BIN/forehand" stop "$WORK/empty"
grep -q "no readable launch.json" "$WORK/out.txt" || fail "not a run dir: $(cat "$WORK/out.txt")"
expect_rc 2 "$BIN/forehand" stop "$WORK/no-such-thing.yaml"
echo "  ok: not running -> 3, not a run directory or mission -> 2"
echo "stop: ok"
