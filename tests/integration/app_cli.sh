#!/usr/bin/env bash
# Every executable answers --help, and every app --example and --interface.
source "$(dirname "$0")/lib.sh"
for app in sim pid helm; do
  exe="$BIN/forehand-$app"
  "$exe" --help | grep -q "Exit codes" || fail "forehand-$app --help"
  "$exe" --example > "$WORK/$app.yaml" || fail "forehand-$app --example exit code"
  grep -q "vessels:" "$WORK/$app.yaml" || fail "forehand-$app --example has no vessel block"
  "$exe" --interface | grep -q "PUBLISHES" || fail "forehand-$app --interface"
  set +e; "$exe" --bogus >/dev/null 2>&1; rc=$?; set -e
  [ "$rc" = 2 ] || fail "forehand-$app --bogus should exit 2, got $rc"
done
"$BIN/forehand" --help | grep -q "Examples" || fail "forehand --help"
for sub in run launch deploy return station allstop; do
  "$BIN/forehand" "$sub" --help | grep -q "Example" || fail "forehand $sub --help has no example"
done
set +e; "$BIN/forehand" 2>/dev/null; rc=$?; set -e
[ "$rc" = 2 ] || fail "forehand with no subcommand should exit 2, got $rc"
echo "app_cli: ok"
