#!/usr/bin/env bash
# The live five-vessel mission (30 processes over LCM udpm and Cyclone DDS, and a logger per
# community) at rising warps: per warp, the worst ratio of any app's measured to configured rate
# (mission time), the CPU time of the whole run per wall second, and the summed peak RSS of all
# app processes. The highest warp whose worst ratio stays >= 0.95 is the figure. Printed, not
# asserted. Each warp runs with each receiver in RECEIVERS, alternating, so they are compared in
# the same run: "own" (UdpmBus and forehand-logger, the default) and "liblcm" (liblcm's receiver
# and lcm-logger, as before; FOREHAND_RECEIVER=liblcm).
#   scripts/bench_fleet.sh [warps...]      (default: 5 10 20 30 40 60)
#   RECEIVERS=own scripts/bench_fleet.sh 50      (default RECEIVERS="own liblcm")
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh  # builds the apps; a namespace of its own: no other launch's udpm traffic in the figures
warps=("$@"); [ ${#warps[@]} -gt 0 ] || warps=(5 10 20 30 40 60)
read -r -a receivers <<< "${RECEIVERS:-own liblcm}"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
sed 's/start_deployed: false/start_deployed: true/' missions/fleet/five.yaml > "$out/five.yaml"
echo "five.yaml live, ~40 s of wall time per row; $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores"
printf "%6s %8s %12s %14s %10s %11s\n" warp receiver worst_ratio cpu_per_wall peak_MiB encounters
declare -A best
for r in "${receivers[@]}"; do best[$r]=0; done
for w in "${warps[@]}"; do
  mission_s=$(python3 -c "print(int(min(2400, 40 * $w)))")   # ~40 s of wall time per warp
  for r in "${receivers[@]}"; do
    receiver_env=(); [ "$r" = liblcm ] && receiver_env=(FOREHAND_RECEIVER=liblcm)
    rm -rf "$out/run"
    env "${receiver_env[@]}" /usr/bin/time -f "%U %S %e" -o "$out/time" build/bin/forehand launch "$out/five.yaml" --warp "$w" \
      --duration "$mission_s" --out "$out/run" -q > /dev/null 2>&1 || true
    ok=$(python3 - "$out/run/summary.json" "$out/time" "$w" "$r" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); u, k, e = map(float, open(sys.argv[2]).read().split())
mem = sum(a["peak_rss_mib"] for a in s["apps"].values())
print(f"{sys.argv[3]:>6} {sys.argv[4]:>8} {s['worst_rate_ratio']:12.3f} {(u + k) / e:14.2f} {mem:10.1f} {s['encounters']['encounters']:11d}",
      file=sys.stderr)
print(1 if s["worst_rate_ratio"] >= 0.95 else 0)
PY
)
    [ "$ok" = 1 ] && best[$r]=$w
  done
done 2>&1
for r in "${receivers[@]}"; do echo "highest warp with every app within 5% of its rate ($r): ${best[$r]}"; done
