#!/usr/bin/env bash
# CPU per run of thesis batch 6 on the in-process host with its LocalBus and with LCM's memq (the
# bus before), from the same build in the same run: the two alternate ROUNDS times, so the ratio
# is measured side by side, never against an old number. Both write the same logs (BusKinds test).
#   scripts/bench_batch.sh [RUNS_PER_GROUP] [ROUNDS]     default 2 runs per group (4 runs), 2 rounds
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-2}
rounds=${2:-2}
scripts/setup.sh apps >/dev/null
F=build/bin/forehand
work=$(mktemp -d -p "${TMPDIR:-/tmp}" bench_batch.XXXX)
trap 'rm -rf "$work"' EXIT
declare -A cpu wall n
for bus in local memq; do cpu[$bus]=0; wall[$bus]=0; n[$bus]=0; done
echo "thesis batch 6, $runs run(s) per group, --jobs 2, $rounds round(s); $(date -u +%Y-%m-%d) on $(nproc) cores"
printf "%-6s %5s %9s %9s %12s\n" bus round "wall s" "CPU s" "CPU s/run"
for ((r = 1; r <= rounds; r++)); do
  for bus in local memq; do
    rm -rf "$work/out"
    /usr/bin/time -f "%e %U %S" -o "$work/time" \
      "$F" batch missions/experiments/batch6.yaml --runs "$runs" --jobs 2 --bus "$bus" --drop-logs -q --out "$work/out" \
      > /dev/null 2> "$work/err" || { cat "$work/err" >&2; exit 1; }
    read -r e u s < "$work/time"
    total=$(python3 -c "print($u + $s)")
    count=$((2 * runs))
    printf "%-6s %5d %9.1f %9.1f %12.2f\n" "$bus" "$r" "$e" "$total" "$(python3 -c "print($total / $count)")"
    cpu[$bus]=$(python3 -c "print(${cpu[$bus]} + $total)")
    wall[$bus]=$(python3 -c "print(${wall[$bus]} + $e)")
    n[$bus]=$((n[$bus] + count))
  done
done
python3 - "${cpu[local]}" "${n[local]}" "${cpu[memq]}" "${n[memq]}" "${wall[local]}" "${wall[memq]}" <<'PY'
import sys
cl, nl, cm, nm, wl, wm = map(float, sys.argv[1:])
per_l, per_m = cl / nl, cm / nm
sim = 11000.0  # simulated seconds per batch 6 run
print(f"LocalBus: {per_l:.2f} CPU s per run ({sim / per_l:.0f} simulated s per CPU s); memq: {per_m:.2f} ({sim / per_m:.0f})")
print(f"memq / LocalBus CPU per run: {per_m / per_l:.2f}x; wall: {wm / wl:.2f}x")
print(f"full batch 6 (90 runs, --jobs 2) at this rate: about {90 * per_l / 2 / 60:.1f} min with LocalBus, {90 * per_m / 2 / 60:.1f} min with memq")
PY
