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

# Issue 12: holes in the input checks, each now a plain error with exit 2.
base='name: holes
vessels:
  - name: a
    start: {x: 0, y: 0, heading: 90, speed: 0}'
printf '%s\nmulticast_group: notanip\n' "$base" > "$WORK/bad_multicast.yaml"
check "$WORK/bad_multicast.yaml" "multicast_group" "'notanip' is not an IPv4 multicast address"
printf 'duration: 10\n%s\nduration: 20\n' "$base" > "$WORK/bad_duplicate_key.yaml"
check "$WORK/bad_duplicate_key.yaml" "bad_duplicate_key.yaml:6: duration" "duplicate key (first at line 1)"
printf '%s\n    helm:\n      behaviors:\n        - {type: waypoint, name: w, points: "60abc,90zz:110,90"}\n' "$base" > "$WORK/bad_seglist.yaml"
check "$WORK/bad_seglist.yaml" "vessels[0].helm.behaviors[0].points" "'60abc,90zz:110,90' is not a point list"
printf '%s\n    helm:\n      domain: {speed_step: 1e-7}\n' "$base" > "$WORK/bad_domain.yaml"
check "$WORK/bad_domain.yaml" "vessels[0].helm.domain" "gives 50000001 points from 0 to 5, over the limit of 100000"
{ printf '%s\n#' "$base"; head -c 2000000 /dev/zero | tr '\0' x; echo; } > "$WORK/bad_big.yaml"
check "$WORK/bad_big.yaml" "mission file is larger than 1 MiB" "at most 1048576 bytes"
check "$SRC/tests/unit/mission/fuzz_cases/map_as_key.yaml" "map_as_key.yaml:3" "a key must be a plain name, not a list or mapping"
set +e; timeout 10 "$BIN/forehand" run /dev/zero --out "$WORK/zero" -q 2> "$WORK/stderr"; rc=$?; set -e
[ "$rc" = 2 ] || fail "/dev/zero: exit $rc, want 2 (124 = hung)"
grep -qF "/dev/zero: the mission file is not a regular file" "$WORK/stderr" || fail "/dev/zero: $(cat "$WORK/stderr")"
echo "  ok: $(cat "$WORK/stderr")"

# Command-line numbers: NaN, infinity, garbage and out-of-range values, each in plain words.
check_cli() {  # check_cli WANT_TEXT ARGS...: exit 2, WANT_TEXT on stderr, no run directory
  local want=$1; shift
  set +e; timeout 20 "$@" > "$WORK/stdout" 2> "$WORK/stderr"; rc=$?; set -e
  [ "$rc" = 2 ] || fail "$*: exit $rc, want 2: $(cat "$WORK/stderr")"
  grep -qF -- "$want" "$WORK/stderr" || fail "$*: stderr does not say '$want': $(cat "$WORK/stderr")"
  ! grep -qE '[0-9]{20}' "$WORK/stderr" || fail "$*: a huge number in the message: $(cat "$WORK/stderr")"
  [ ! -e "$WORK/cli-out" ] || fail "$*: created a run directory"
  echo "  ok: $* -> $(head -1 "$WORK/stderr")"
}
A="$SRC/missions/alpha.yaml"
check_cli "--duration: 'nan' is not a finite number" "$BIN/forehand" run "$A" --duration nan --out "$WORK/cli-out"
check_cli "--duration: 'abc' is not a number" "$BIN/forehand" run "$A" --duration abc --out "$WORK/cli-out"
check_cli "--duration: -5 is out of range; allowed: a number > 0" "$BIN/forehand" run "$A" --duration -5 --out "$WORK/cli-out"
check_cli "--seed: '1.5' is not a whole number" "$BIN/forehand" run "$A" --seed 1.5 --out "$WORK/cli-out"
check_cli "--seed: 99999999999 is out of range; allowed: a whole number in [0, 2147483647]" \
  "$BIN/forehand" run "$A" --seed 99999999999 --out "$WORK/cli-out"
check_cli "--warp: 'nan' is not a finite number" "$BIN/forehand" launch "$A" --warp nan --out "$WORK/cli-out"
check_cli "--warp: 1e+300 is out of range; allowed: a number in [0.01, 1000]" "$BIN/forehand" launch "$A" --warp 1e300 --out "$WORK/cli-out"
check_cli "--timeout: 'inf' is not a finite number" "$BIN/forehand" deploy "$A" --timeout inf
check_cli "--listen: 'nan' is not a finite number" "$BIN/forehand" status "$A" --listen nan
check_cli "--jobs: 0 is out of range; allowed: a whole number in [1, 256]" "$BIN/forehand" batch "$A" --jobs 0
check_cli "--max-points: 'lots' is not a whole number" "$BIN/forehand" replay "$WORK" --max-points lots
check_cli "--warp: 'nan' is not a finite number" "$BIN/forehand-sim" "$A" --vessel henry --warp nan
check_cli "forehand: 'bogus' is not a forehand subcommand; allowed: run launch" "$BIN/forehand" bogus
"$BIN/forehand-garble" --help > "$WORK/garble.txt" || fail "forehand-garble --help: exit $?"
grep -q "usage: forehand-garble MISSION" "$WORK/garble.txt" || fail "forehand-garble --help: $(cat "$WORK/garble.txt")"
echo "bad_input: ok"
