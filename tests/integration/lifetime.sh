#!/usr/bin/env bash
# No process outlives its launch. kill -9 of `forehand launch`: every app and logger it started
# ends at once (PR_SET_PDEATHSIG), none is left running with PPID 1. A launcher that is stopped
# rather than dead: each app still ends at its mission-duration deadline.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
M="$SRC/missions/fleet/two.yaml"
L="$WORK/run/launch.json"
pids_of() {  # pids_of LAUNCH_JSON [logger|app]: the pids of the launch's loggers or apps
  json "$1" "' '.join(str(p['pid']) for p in j['processes'] if (p['app'] == 'logger') == ('$2' == 'logger'))"
}

"$BIN/forehand" launch "$M" --warp 10 --duration 600 --out "$WORK/run" -q > "$WORK/launch.txt" 2>&1 &
launcher=$!
wait_until 20 "launch.json written" test -f "$L"
apps=$(pids_of "$L" app); loggers=$(pids_of "$L" logger)
[ "$(wc -w <<< "$apps")" -ge 10 ] || fail "too few apps in launch.json: $apps"
# shellcheck disable=SC2086
wait_until 10 "every process of the launch running" all_alive $apps $loggers
kill -KILL "$launcher"
wait "$launcher" 2>/dev/null || true
# shellcheck disable=SC2086
wait_until 10 "every app and logger gone after kill -9 of the launcher" none_alive $apps $loggers
echo "  ok: kill -9 of the launcher ended all $(wc -w <<< "$apps $loggers") processes"

# The deadline: apps end by themselves 5 s of wall time after the mission's end, even while
# their launcher is stopped (SIGSTOP) and cannot stop them.
L="$WORK/run2/launch.json"
"$BIN/forehand" launch "$M" --warp 10 --duration 40 --out "$WORK/run2" -q > "$WORK/launch2.txt" 2>&1 &
launcher=$!
wait_until 20 "launch.json written" test -f "$L"
apps=$(pids_of "$L" app); loggers=$(pids_of "$L" logger)
json "$L" "all('--duration' in p['argv'] for p in j['processes'] if p['app'] != 'logger')" | grep -q True \
  || fail "apps started without a --duration deadline: $(cat "$L")"
kill -STOP "$launcher"
# Mission end 4 s of wall time after wall0, the deadline 5 s later: well inside 30 s.
# shellcheck disable=SC2086
wait_until 30 "apps ended at their deadline while the launcher was stopped" none_alive $apps
# shellcheck disable=SC2086
all_alive $loggers || fail "loggers ended before their launcher"
kill -KILL "$launcher"; kill -CONT "$launcher" 2>/dev/null || true
wait "$launcher" 2>/dev/null || true
# shellcheck disable=SC2086
wait_until 10 "loggers gone after the launcher" none_alive $loggers
echo "  ok: apps ended at their deadline with the launcher stopped; loggers with the launcher"
echo "lifetime: ok"
