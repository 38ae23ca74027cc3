#!/usr/bin/env bash
# The largest live fleet at warp 1 (issue 18 item 4): for each N a generated traffic mission
# (`forehand mission traffic --vessels N`: sim, pid, helm and bridge per vessel, a density app on
# ownship, plus the shoreside group) is launched at warp 1 in a network namespace of its own for
# SECONDS mission seconds; per N it prints
# the worst ratio of any app's measured to configured rate (summary.json), the processes, CPU in
# cores, and the summed and largest peak RSS. The largest N whose worst ratio stays >= 0.95 is the
# figure. Printed, not asserted.
#   scripts/bench_live_scale.sh [SECONDS] [N...]     default 60 s, N = 10 20 30 40 50 60
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh
secs=${1:-60}
shift || true
ns=("$@"); [ ${#ns[@]} -gt 0 ] || ns=(10 20 30 40 50 60)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
echo "live traffic missions at warp 1, $secs mission s each (seed 1); $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores"
printf "%5s %6s %12s %7s %12s %14s %11s\n" N procs worst_ratio cores "RSS sum MiB" "largest MiB" encounters
best=0
for n in "${ns[@]}"; do
  build/bin/forehand mission traffic --vessels "$n" --seed 1 --duration "$secs" -o "$out/t$n.yaml" > /dev/null
  /usr/bin/time -f "%U %S %e" -o "$out/time.$n" build/bin/forehand launch "$out/t$n.yaml" --warp 1 \
    --out "$out/run$n" -q > "$out/launch$n.log" 2>&1 || true
  if [ ! -f "$out/run$n/summary.json" ]; then
    printf "%5d  launch failed: %s\n" "$n" "$(tail -1 "$out/launch$n.log")"
    continue
  fi
  ok=$(python3 - "$out/run$n/summary.json" "$out/time.$n" "$n" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); u, k, e = map(float, open(sys.argv[2]).read().split())
apps = s["apps"].values()
rss = [a["peak_rss_mib"] for a in apps]
ratio = s["worst_rate_ratio"]
print(f"{sys.argv[3]:>5} {len(rss):6d} {ratio:12.3f} {(u + k) / e:7.2f} {sum(rss):12.0f} {max(rss):14.1f} {s['encounters']['encounters']:11d}",
      file=sys.stderr)
print(1 if ratio >= 0.95 else 0)
PY
)
  [ "$ok" = 1 ] && best=$n
  rm -rf "$out/run$n"
done 2>&1
echo "largest N with every app within 5% of its rate at warp 1: $best"
