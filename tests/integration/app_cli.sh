#!/usr/bin/env bash
# Every executable answers --help, and every app --example and --interface.
source "$(dirname "$0")/lib.sh"
for app in sim pid helm; do
  exe="$BIN/forehand-$app"
  "$exe" --help | grep "Exit codes" > /dev/null || fail "forehand-$app --help"
  "$exe" --example > "$WORK/$app.yaml" || fail "forehand-$app --example exit code"
  grep -q "vessels:" "$WORK/$app.yaml" || fail "forehand-$app --example has no vessel block"
  "$exe" --interface | grep -q "PUBLISHES" || fail "forehand-$app --interface"
  set +e; "$exe" --bogus >/dev/null 2>&1; rc=$?; set -e
  [ "$rc" = 2 ] || fail "forehand-$app --bogus should exit 2, got $rc"
done
"$BIN/forehand" --help | grep "Examples" > /dev/null || fail "forehand --help"
for sub in run launch deploy return station allstop status stop encounters colregs replay batch "log info" "log csv" \
           "log clip" "log grep" plot mission "mission traffic"; do
  # shellcheck disable=SC2086  # "log info" is a subcommand and its own subcommand
  "$BIN/forehand" $sub --help | grep "Example" > /dev/null || fail "forehand $sub --help has no example"
done
# A log tool on something that is no LCM log: exit 1 naming the file.
echo "not a log" > "$WORK/text.lcmlog"
set +e; "$BIN/forehand" log info "$WORK/text.lcmlog" > /dev/null 2> "$WORK/err"; rc=$?; set -e
[ "$rc" = 1 ] || fail "forehand log info on a text file: exit $rc, want 1"
grep -q "text.lcmlog: not an LCM log" "$WORK/err" || fail "forehand log info on a text file: $(cat "$WORK/err")"
# forehand plot of a real run (forehand run of the textbook heading step): a path per series with a
# point per NAV message, exit 1 naming the fields for an unknown one, and a warning for a cut log.
"$BIN/forehand" run "$SRC/missions/moos/heading_step.yaml" --out "$WORK/hs" > /dev/null 2>&1 || fail "forehand run heading_step"
"$BIN/forehand" plot "$WORK/hs" henry:NAV.heading henry:DESIRED.heading -o "$WORK/hs.svg" > "$WORK/out" || fail "forehand plot: $(cat "$WORK/out")"
nav=$("$BIN/forehand" log csv "$WORK/hs/logs/henry.lcmlog" NAV | tail -n +2 | wc -l)
grep -q "henry:NAV.heading" "$WORK/hs.svg" || fail "forehand plot: no henry:NAV.heading path"
desired=$("$BIN/forehand" log csv "$WORK/hs/logs/henry.lcmlog" DESIRED | tail -n +2 | wc -l)
grep -q "2 series, $((nav + desired)) points" "$WORK/out" || fail "forehand plot: want $nav + $desired points: $(cat "$WORK/out")"
set +e; "$BIN/forehand" plot "$WORK/hs" henry:NAV.hdg -o "$WORK/x.svg" 2> "$WORK/err"; rc=$?; set -e
[ "$rc" = 1 ] || fail "forehand plot of an unknown field: exit $rc, want 1"
grep -q "has no field hdg; numeric fields: heading" "$WORK/err" || fail "forehand plot of an unknown field: $(cat "$WORK/err")"
mkdir -p "$WORK/cut/logs"
head -c 200000 "$WORK/hs/logs/henry.lcmlog" > "$WORK/cut/logs/henry.lcmlog"
"$BIN/forehand" plot "$WORK/cut" henry:NAV.heading -o "$WORK/cut.svg" > /dev/null 2> "$WORK/err" || fail "forehand plot of a cut log: $(cat "$WORK/err")"
grep -q "warning: .*henry.lcmlog: event cut short" "$WORK/err" || fail "forehand plot of a cut log: no warning: $(cat "$WORK/err")"
# The mission generator: the same options write the same file; bad values exit 2 naming the
# option; a file that cannot be written exits 1.
"$BIN/forehand" mission traffic --vessels 12 --seed 3 -o "$WORK/t1.yaml" > /dev/null || fail "mission traffic"
"$BIN/forehand" mission traffic --vessels 12 --seed 3 -o "$WORK/t2.yaml" > /dev/null || fail "mission traffic"
cmp -s "$WORK/t1.yaml" "$WORK/t2.yaml" || fail "mission traffic: the same seed wrote two different files"
[ "$(grep -c "^  - name: " "$WORK/t1.yaml")" = 12 ] || fail "mission traffic --vessels 12: not 12 vessels"
for bad in "--vessels 1" "--vessels 12 --area 100" "--vessels 12 --base-port 65530" "--vessels x"; do
  # shellcheck disable=SC2086  # each is several words
  set +e; "$BIN/forehand" mission traffic $bad -o "$WORK/bad.yaml" > /dev/null 2> "$WORK/err"; rc=$?; set -e
  [ "$rc" = 2 ] || fail "mission traffic $bad: exit $rc, want 2"
  option=${bad##*--}; option="--${option%% *}"
  grep -F -- "$option" "$WORK/err" > /dev/null || fail "mission traffic $bad: the error does not name $option: $(cat "$WORK/err")"
done
set +e; "$BIN/forehand" mission traffic --vessels 5 -o "$WORK/no/such/dir/t.yaml" > /dev/null 2> "$WORK/err"; rc=$?; set -e
[ "$rc" = 1 ] || fail "mission traffic into a missing folder: exit $rc, want 1"
set +e; "$BIN/forehand" 2>/dev/null; rc=$?; set -e
[ "$rc" = 2 ] || fail "forehand with no subcommand should exit 2, got $rc"
echo "app_cli: ok"
