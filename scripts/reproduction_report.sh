#!/usr/bin/env bash
# All six thesis batches and one report (Markdown + the batches' SVG plots), issue 14 item 4.
#   scripts/reproduction_report.sh [RUNS_PER_GROUP] [DIR]
# RUNS_PER_GROUP: at most this many runs per group (default: every run of each batch, 324 runs in
# all - about 7 minutes on an idle 2-core machine); DIR (default batches/reproduction) gets batch1 .. batch6 and
# report.md. A finished batch in DIR is reused (forehand batch resumes), so a killed report goes on.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS="${1:-}"
DIR="${2:-batches/reproduction}"
F=build/bin/forehand
[ -x "$F" ] || { echo "reproduction_report: build first (scripts/setup.sh)" >&2; exit 1; }
mkdir -p "$DIR"
for n in 1 2 3 4 5 6; do
  # A batch finished by an earlier call keeps the wall time it took then.
  if [ -f "$DIR/batch$n/summary.json" ] && [ -f "$DIR/batch$n.time" ]; then continue; fi
  args=(batch "missions/experiments/batch$n.yaml" --jobs 2 --drop-logs --out "$DIR/batch$n" -q)
  [ -n "$RUNS" ] && args+=(--runs "$RUNS")
  start=$(date +%s)
  "$F" "${args[@]}" > "$DIR/batch$n.log" 2>&1 || { echo "reproduction_report: batch $n failed, see $DIR/batch$n.log" >&2; exit 1; }
  echo "batch$n ${RUNS:-all} $(( $(date +%s) - start ))" > "$DIR/batch$n.time"
  echo "batch $n done in $(( $(date +%s) - start )) s" >&2
done
cat "$DIR"/batch[1-6].time > "$DIR/timing.txt"
scripts/batch_report.py reproduction "$DIR" --timing "$DIR/timing.txt" > "$DIR/report.md"
echo "report: $DIR/report.md" >&2
