# Shared helpers for the integration scripts. Each script gets FOREHAND_BIN and FOREHAND_SRC.
set -euo pipefail
BIN="${FOREHAND_BIN:?}"
SRC="${FOREHAND_SRC:?}"
WORK=$(mktemp -d)
# FOREHAND_KEEP_WORK=1 keeps the scratch directory (logs, screenshots) for a look after a failure.
if [ "${FOREHAND_KEEP_WORK:-}" = 1 ]; then trap 'echo "work directory kept: $WORK" >&2' EXIT; else trap 'rm -rf "$WORK"' EXIT; fi
fail() { echo "FAIL: $*" >&2; exit 1; }

# Re-runs the calling script inside its own network namespace with multicast routed over lo,
# so udpm traffic of one test never reaches another (PLATFORM.md).
in_own_netns() {
  if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then
    exec unshare -rn env FOREHAND_IN_NETNS=1 bash "$0" "$@"
  fi
  ip link set lo up
  ip route add 224.0.0.0/4 dev lo
}

json() {  # json FILE EXPR  -> prints the value of a python expression over the document j
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}

capture() {  # capture CMD ARGS... -> stdout in $WORK/out, stderr in $WORK/err, exit code in $rc
  set +e; "$@" > "$WORK/out" 2> "$WORK/err"; rc=$?; set -e
}
want_rc() {  # want_rc CODE WHAT: fails unless the last capture exited with CODE
  [ "$rc" = "$1" ] || fail "$2: exit $rc, want $1 (stderr: $(cat "$WORK/err"))"
}

# wait_until SECONDS WHAT CMD...: runs CMD every 0.1 s until it succeeds; fails the test naming
# WHAT when SECONDS pass first. Integration scripts wait for conditions, never for fixed times.
wait_until() {
  local seconds=$1 what=$2; shift 2
  local deadline=$((SECONDS + seconds))
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "not within ${seconds} s: $what"
    sleep 0.1
  done
}

# alive PID: the process runs (a zombie, exited but not yet reaped, does not count).
alive() {
  [ -r "/proc/$1/stat" ] || return 1
  local state
  state=$(sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ -n "$state" ] && [ "$state" != Z ] && [ "$state" != X ]
}
all_alive() { for p in "$@"; do alive "$p" || return 1; done; }
none_alive() { for p in "$@"; do ! alive "$p" || return 1; done; }

# launch_two_deployed DURATION: missions/fleet/two.yaml with both vessels deployed from the start,
# launched at warp 10 in the background into $WORK/run; sets M (the mission), L (its
# launch.json) and launcher (the launcher's pid).
launch_two_deployed() {
  sed -e 's/start_deployed: false/start_deployed: true/' "$SRC/missions/fleet/two.yaml" > "$WORK/two.yaml"
  M="$WORK/two.yaml"
  L="$WORK/run/launch.json"
  "$BIN/forehand" launch "$M" --warp 10 --duration "$1" --out "$WORK/run" -q > "$WORK/launch.txt" 2>&1 &
  launcher=$!
}
