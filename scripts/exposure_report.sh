#!/usr/bin/env bash
# The README's "Exposure: which figure answers which question" figures: one thesis batch with the
# exposure metrics, both counting semantics, the rate tests and power side by side, dated.
#   scripts/exposure_report.sh [EXPERIMENT] [RUNS_PER_GROUP] [OUT]
# defaults: missions/experiments/batch6.yaml, 10 runs per group, /tmp/forehand-exposure-report.
# Runs the batch (--jobs 2 --drop-logs; a finished OUT is reused, not rerun) and prints Markdown.
set -euo pipefail
cd "$(dirname "$0")/.."
EXP="${1:-missions/experiments/batch6.yaml}"
RUNS="${2:-10}"
OUT="${3:-/tmp/forehand-exposure-report}"
F=build/bin/forehand
[ -x "$F" ] || { echo "exposure_report: build first (scripts/setup.sh)" >&2; exit 1; }
reused=0
[ -f "$OUT/summary.json" ] && reused=1
start=$(date +%s)
mkdir -p "$(dirname "$OUT")"
"$F" batch "$EXP" --runs "$RUNS" --jobs 2 --drop-logs --out "$OUT" -q > "$OUT.log" 2>&1 || { cat "$OUT.log" >&2; exit 1; }
wall="$(( $(date +%s) - start )) s wall"
[ "$reused" = 1 ] && wall="a finished batch in $OUT reused"
scripts/batch_report.py table "$OUT" --header \
  "$(basename "$EXP"), $RUNS runs per group, --jobs 2, $wall; $(date +%F) on $(nproc) cores"
