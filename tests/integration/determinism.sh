#!/usr/bin/env bash
# Same seed, same mission: bit-identical LCM logs from forehand run.
source "$(dirname "$0")/lib.sh"
for i in 1 2; do
  "$BIN/forehand" run "$SRC/missions/alpha.yaml" --duration 400 --seed 7 --out "$WORK/r$i" -q > /dev/null
done
for f in "$WORK"/r1/logs/*.lcmlog; do
  cmp "$f" "$WORK/r2/logs/$(basename "$f")" || fail "$(basename "$f") differs between two runs with seed 7"
done
[ -s "$WORK/r1/logs/henry.lcmlog" ] || fail "empty log"
echo "determinism: ok ($(stat -c %s "$WORK/r1/logs/henry.lcmlog") bytes identical)"
