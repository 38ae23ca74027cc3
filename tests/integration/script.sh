#!/usr/bin/env bash
# The mission script (uTimerScript) runs alike on both hosts: tests/integration/fixtures/
# scripted.yaml deploys henry at 5 s, calls it home at 40 s and puts it on station 10 s after its
# helm first reports RETURNING. In-process and launched (real processes, warp 10, in a network
# namespace of its own), henry's helm changes mode at the same mission times (within 1 s: the
# process host's timing; at the fixture's warp 20 that was 50 ms of wall time, which a loaded
# machine missed), and the script's commands are in the shoreside log.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
M="$SRC/tests/integration/fixtures/scripted.yaml"
"$BIN/forehand" run "$M" --out "$WORK/inproc" -q > /dev/null || fail "forehand run failed"
"$BIN/forehand" launch "$M" --warp 10 --out "$WORK/launched" -q > "$WORK/launch.txt" 2>&1 || fail "launch failed: $(cat "$WORK/launch.txt")"
python3 - "$WORK/inproc/summary.json" "$WORK/launched/summary.json" <<'PY' || fail "the two hosts disagree"
import json, sys
a, b = (json.load(open(p))["vessels"]["henry"]["modes"] for p in sys.argv[1:])
print("  in-process:", a)
print("  launched:  ", b)
want = ["ACTIVE:SURVEYING", "ACTIVE:RETURNING", "ACTIVE:STATION-KEEPING"]
for run in (a, b):
    assert [m for _, m in run if m in want] == want, f"modes {run}"
for mode in want:
    ta = next(t for t, m in a if m == mode)
    tb = next(t for t, m in b if m == mode)
    assert abs(ta - tb) <= 1.0, f"{mode}: in-process at {ta} s, launched at {tb} s"
assert 5 <= next(t for t, m in a if m == want[0]) <= 5.5
assert 40 <= next(t for t, m in a if m == want[1]) <= 40.5
PY
"$BIN/forehand" log grep "$WORK/launched/logs/shoreside.lcmlog" forehand-script > "$WORK/grep.txt" 2>&1 || true
n=$(grep -c '"sender":"forehand-script"' "$WORK/grep.txt" || true)
[ "$n" -ge 3 ] || fail "the script's commands are not in the shoreside log ($n found): $(head -3 "$WORK/grep.txt")"
echo "script: ok ($n script commands logged)"
