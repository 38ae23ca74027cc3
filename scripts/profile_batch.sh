#!/usr/bin/env bash
# Where a thesis batch 6 run's CPU goes, on the LocalBus and on LCM memq (the bus before): one run
# per group of batch 6 under `perf record` for each bus, then the top entries of `perf report`
# (self time, by library and symbol). Installs perf from Debian when it is missing.
#   scripts/profile_batch.sh [PERCENT_LIMIT]     default: entries of at least 2 % each
set -euo pipefail
cd "$(dirname "$0")/.."
limit=${1:-2}
scripts/setup.sh apps >/dev/null
if ! command -v perf >/dev/null; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq linux-perf >/dev/null
fi
work=$(mktemp -d -p "${TMPDIR:-/tmp}" profile_batch.XXXX)
trap 'rm -rf "$work"' EXIT
echo "thesis batch 6, 1 run per group, --jobs 1; $(date -u +%Y-%m-%d); perf self time, entries >= $limit %"
for bus in local memq; do
  perf record -q -F 499 -g -o "$work/$bus.data" \
    build/bin/forehand batch missions/experiments/batch6.yaml --runs 1 --jobs 1 --bus "$bus" --drop-logs -q --out "$work/$bus" \
    > /dev/null 2> "$work/$bus.err" || { cat "$work/$bus.err" >&2; exit 1; }
  echo
  echo "--bus $bus:"
  perf report -i "$work/$bus.data" --stdio --no-children --sort dso,symbol --percent-limit "$limit" 2>/dev/null \
    | grep -E '^ +[0-9.]+%' | sed -E 's/\[\.\] |\[k\] //; s/[[:space:]]+$//; s/ {2,}/  /g; s/( +-)+$//' | cut -c1-110 | head -15
done
