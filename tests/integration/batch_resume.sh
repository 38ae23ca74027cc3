#!/usr/bin/env bash
# forehand batch is resumable: SIGKILL the whole process group after the first run has finished and
# while the second is half-written; the same command then redoes only the unfinished runs and
# every run is present exactly once. A different experiment in the same folder is refused.
source "$(dirname "$0")/lib.sh"
EXP="$SRC/tests/integration/fixtures/batch_small.yaml"
OUT="$WORK/b"
count_rows() { { find "$OUT/runs" -name row.json 2> /dev/null || true; } | wc -l; }
count_dirs() { { find "$OUT/runs" -mindepth 1 -maxdepth 1 -type d 2> /dev/null || true; } | wc -l; }
# A run takes well under a second, so the kill may land between two runs rather than inside one:
# then the whole first phase is tried again (at most 5 times).
for attempt in 1 2 3 4 5; do
  rm -rf "$OUT"
  setsid "$BIN/forehand" batch "$EXP" --jobs 1 --out "$OUT" -q > "$WORK/first.txt" 2>&1 &
  pid=$!
  # Wait (bounded, not timed) for one finished run and a second run directory in progress.
  for _ in $(seq 1200); do
    finished=$(count_rows)
    started=$(count_dirs)
    [ "$finished" -ge 1 ] && [ "$started" -gt "$finished" ] && break
    kill -0 "$pid" 2> /dev/null || fail "the batch ended before it could be killed: $(cat "$WORK/first.txt")"
    sleep 0.1
  done
  kill -KILL -- "-$pid"
  wait "$pid" 2> /dev/null || true
  finished=$(count_rows)
  started=$(count_dirs)
  [ "$finished" -ge 1 ] && [ "$finished" -lt 4 ] && [ "$started" -gt "$finished" ] && break
  [ "$attempt" -lt 5 ] || fail "5 kills, none inside a run: $finished finished, $started started at the last"
done
[ ! -e "$OUT/runs.csv" ] || fail "runs.csv written by a killed batch"
mkdir "$WORK/before"
for r in "$OUT"/runs/*/row.json; do cp -p "$r" "$WORK/before/$(basename "$(dirname "$r")").json"; done

"$BIN/forehand" batch "$EXP" --jobs 2 --out "$OUT" -q > "$WORK/second.txt" 2> "$WORK/second.err" ||
  fail "the resumed batch failed: $(cat "$WORK/second.txt" "$WORK/second.err")"
grep -q "4 runs ($finished already finished)" "$WORK/second.err" || fail "resume did not see $finished finished runs: $(cat "$WORK/second.err")"
grep -q "Throughput: $((4 - finished)) runs" "$WORK/second.txt" || fail "resume ran other than the $((4 - finished)) missing runs: $(cat "$WORK/second.txt")"
for b in "$WORK"/before/*.json; do  # finished runs were not redone: their rows are the same files
  run=$(basename "$b" .json)
  [ "$(stat -c %Y "$b")" = "$(stat -c %Y "$OUT/runs/$run/row.json")" ] && cmp -s "$b" "$OUT/runs/$run/row.json" ||
    fail "$run was redone"
done
python3 - "$OUT" <<'PY' || fail "runs.csv does not hold every run exactly once"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/runs.csv")))
ids = sorted((r["group"], int(r["index"])) for r in rows)
assert ids == [("control", 0), ("control", 1), ("density", 0), ("density", 1)], ids
assert len(json.load(open(sys.argv[1] + "/runs.json"))) == 4
PY
# The same results as a batch that was never interrupted (and that drops its logs once summarised).
"$BIN/forehand" batch "$EXP" --jobs 2 --drop-logs --out "$WORK/fresh" -q > /dev/null 2>&1 || fail "fresh batch failed"
cmp "$OUT/runs.csv" "$WORK/fresh/runs.csv" || fail "the resumed batch's runs.csv differs from an uninterrupted one"
[ -z "$(find "$WORK/fresh/runs" -name '*.lcmlog')" ] || fail "--drop-logs left logs behind"
[ -s "$WORK/fresh/runs/density-1/summary.json" ] || fail "--drop-logs dropped the summary"
# A third run of the command redoes nothing.
"$BIN/forehand" batch "$EXP" --out "$OUT" -q > "$WORK/third.txt" 2> "$WORK/third.err" || fail "third run failed"
grep -q "4 runs (4 already finished)" "$WORK/third.err" || fail "third run: $(cat "$WORK/third.err")"
# Another experiment file into the same folder is refused, naming the folder.
sed 's/seed: 11/seed: 12/' "$EXP" > "$WORK/other.yaml"
sed -i "s#\.\./\.\./\.\./missions#$SRC/missions#" "$WORK/other.yaml"
if "$BIN/forehand" batch "$WORK/other.yaml" --out "$OUT" -q > /dev/null 2> "$WORK/other.err"; then fail "a different experiment was accepted"; fi
grep -q "different experiment" "$WORK/other.err" || fail "refusal does not say why: $(cat "$WORK/other.err")"
echo "batch_resume: ok ($finished of 4 finished at the kill, the rest redone once)"
