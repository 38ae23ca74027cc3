#!/usr/bin/env bash
# Without a multicast route every udpm user fails fast (never hangs) with the exact fix,
# and launch leaves no run directory.
source "$(dirname "$0")/lib.sh"
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then exec unshare -rn env FOREHAND_IN_NETNS=1 bash "$0" "$@"; fi
M="$SRC/missions/alpha.yaml"
expect_fix() {  # expect_fix WANT_RC COMMAND...
  local want=$1; shift
  set +e; timeout 30 "$@" > /dev/null 2> "$WORK/err"; rc=$?; set -e
  [ "$rc" = "$want" ] || fail "$*: exit $rc, want $want"
  grep -q "ip route add 224.0.0.0/4 dev lo" "$WORK/err" || fail "$*: no fix in: $(tail -2 "$WORK/err")"
}
expect_fix 3 "$BIN/forehand-sim" "$M" --vessel henry
expect_fix 3 "$BIN/forehand-helm" "$M" --vessel henry
expect_fix 3 "$BIN/forehand" launch "$M" --out "$WORK/run"
[ ! -e "$WORK/run" ] || fail "launch created a run directory without a bus"
expect_fix 1 "$BIN/forehand" deploy "$M"
echo "no_route: ok"
