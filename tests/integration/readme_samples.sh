#!/usr/bin/env bash
# The README's sample outputs still hold: scripts/readme_samples.sh --check re-runs the commands
# whose output the README shows (in a scratch directory) and compares.
source "$(dirname "$0")/lib.sh"
FOREHAND_RUNS="$WORK/runs" bash "$SRC/scripts/readme_samples.sh" --check > "$WORK/out.txt" 2>&1 || fail "$(cat "$WORK/out.txt")"
tail -1 "$WORK/out.txt"
