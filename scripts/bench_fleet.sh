#!/usr/bin/env bash
# The live five-vessel mission (30 processes over LCM udpm and Cyclone DDS) at rising warps:
# per warp, the worst ratio of any app's measured to configured rate (mission time), the CPU
# time of the whole run per wall second, and the summed peak RSS of all app processes.
# The highest warp whose worst ratio stays >= 0.95 is the figure. Printed, not asserted.
#   scripts/bench_fleet.sh [warps...]      (default: 5 10 20 30 40 60)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh  # builds the apps; a namespace of its own: no other launch's udpm traffic in the figures
warps=("$@"); [ ${#warps[@]} -gt 0 ] || warps=(5 10 20 30 40 60)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
sed 's/start_deployed: false/start_deployed: true/' missions/fleet/five.yaml > "$out/five.yaml"
printf "%6s %12s %14s %10s %14s\n" warp worst_ratio cpu_per_wall peak_MiB encounters
best=0
for w in "${warps[@]}"; do
  mission_s=$(python3 -c "print(int(min(2400, 40 * $w)))")   # ~40 s of wall time per warp
  /usr/bin/time -f "%U %S %e" -o "$out/time.$w" build/bin/forehand launch "$out/five.yaml" --warp "$w" \
    --duration "$mission_s" --out "$out/run$w" -q > /dev/null 2>&1 || true
  python3 - "$out/run$w/summary.json" "$out/time.$w" "$w" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); u, k, e = map(float, open(sys.argv[2]).read().split())
mem = sum(a["peak_rss_mib"] for a in s["apps"].values())
print(f"{sys.argv[3]:>6} {s['worst_rate_ratio']:12.3f} {(u + k) / e:14.2f} {mem:10.1f} {s['encounters']['encounters']:14d}")
PY
  ok=$(python3 -c "import json; print(1 if json.load(open('$out/run$w/summary.json'))['worst_rate_ratio'] >= 0.95 else 0)")
  [ "$ok" = 1 ] && best=$w
done
echo "highest warp with every app within 5% of its rate: $best"
