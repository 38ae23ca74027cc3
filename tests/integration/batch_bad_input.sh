#!/usr/bin/env bash
# forehand batch on bad experiment files: exit 2, one line naming the file and the key, no output folder.
source "$(dirname "$0")/lib.sh"
M="$SRC/missions/thesis/batch6_density.yaml"
check() {  # check NAME EXPECTED-TEXT  (the experiment is in $WORK/NAME.yaml)
  local rc=0
  "$BIN/forehand" batch "$WORK/$1.yaml" --out "$WORK/out-$1" -q > "$WORK/$1.out" 2> "$WORK/$1.err" || rc=$?
  [ "$rc" = 2 ] || fail "$1: exit $rc, expected 2: $(cat "$WORK/$1.err")"
  [ "$(wc -l < "$WORK/$1.err")" = 1 ] || fail "$1: expected one line: $(cat "$WORK/$1.err")"
  grep -qF "$WORK/$1.yaml" "$WORK/$1.err" || fail "$1: the file is not named: $(cat "$WORK/$1.err")"
  grep -qF "$2" "$WORK/$1.err" || fail "$1: '$2' not named: $(cat "$WORK/$1.err")"
  [ ! -e "$WORK/out-$1" ] || fail "$1: an output folder was created for a bad experiment"
}
printf 'mission: %s\ngroups: {a: {runs: 2, runz: 1}}\n' "$M" > "$WORK/unknown.yaml"
check unknown "groups.a.runz"
printf 'mission: %s\ngroups: {a: {runs: -2}}\n' "$M" > "$WORK/negative.yaml"
check negative "groups.a.runs"
printf 'mission: %s\ndraws: {s: {uniform: [1, 5], at: vessels.nelson.helm.behaviors.nope.speed}}\ngroups: {a: {runs: 1}}\n' "$M" > "$WORK/path.yaml"
check path "draws.s.at"
printf 'mission: %s\ngroups: {a: {runs: 1, set: {vessels.nelson.start.heading: 400}}}\n' "$M" > "$WORK/value.yaml"
check value "heading"
printf 'mission: nowhere.yaml\ngroups: {a: {runs: 1}}\n' > "$WORK/nomission.yaml"
check nomission "nowhere.yaml"
rc=0
"$BIN/forehand" batch "$WORK/missing.yaml" > /dev/null 2> "$WORK/missing.err" || rc=$?
[ "$rc" = 2 ] && grep -q "missing.yaml: cannot read" "$WORK/missing.err" || fail "missing file: exit $rc: $(cat "$WORK/missing.err")"
rc=0
"$BIN/forehand" batch "$SRC/missions/experiments/batch6.yaml" --jobs 0 > /dev/null 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "--jobs 0: exit $rc"
"$BIN/forehand" batch --help | grep "Example" > /dev/null || fail "batch --help has no example"
echo "batch_bad_input: ok"
