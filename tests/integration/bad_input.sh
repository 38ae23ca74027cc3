#!/usr/bin/env bash
# A bad mission gives one line naming the file, the key and what is allowed; exit code 2; and
# no run directory that looks valid.
source "$(dirname "$0")/lib.sh"
FIX="$SRC/tests/integration/fixtures"
check() {  # check FILE KEY ALLOWED
  local file=$1 key=$2 allowed=$3 out="$WORK/out-$(basename "$1")"
  set +e; "$BIN/forehand" run "$file" --out "$out" -q > "$WORK/stdout" 2> "$WORK/stderr"; rc=$?; set -e
  [ "$rc" = 2 ] || fail "$file: exit $rc, want 2"
  [ "$(wc -l < "$WORK/stderr")" = 1 ] || fail "$file: error is not one line: $(cat "$WORK/stderr")"
  grep -qF "$file" "$WORK/stderr" || fail "$file: error does not name the file: $(cat "$WORK/stderr")"
  grep -qF "$key" "$WORK/stderr" || fail "$file: error does not name $key: $(cat "$WORK/stderr")"
  grep -qF "$allowed" "$WORK/stderr" || fail "$file: error does not say '$allowed': $(cat "$WORK/stderr")"
  [ ! -e "$out/summary.json" ] || fail "$file: left a run directory with summary.json"
  [ ! -e "$out" ] || fail "$file: created a run directory"
  echo "  ok: $(cat "$WORK/stderr")"
}
check "$FIX/bad_unknown_key.yaml" "vessels[0].sim.turn_rat" "allowed: rate, report_rate, turn_rate"
check "$FIX/bad_wrong_type.yaml" "duration" "a number > 0"
check "$FIX/bad_negative_speed.yaml" "vessels[0].helm.behaviors[0].speed" "a number >= 0"
check "$FIX/bad_duplicate_vessel.yaml" "vessels[1].name" "a name used by no other vessel"
check "$FIX/bad_out_of_range.yaml" "vessels[0].sim.turn_rate" "a number in [0, 100]"
set +e; "$BIN/forehand" run "$WORK/no_such_mission.yaml" --out "$WORK/none" 2> "$WORK/stderr"; rc=$?; set -e
[ "$rc" = 2 ] || fail "missing file: exit $rc, want 2"
grep -qF "no_such_mission.yaml" "$WORK/stderr" || fail "missing file not named"
[ ! -e "$WORK/none" ] || fail "missing file: created a run directory"
echo "bad_input: ok"
