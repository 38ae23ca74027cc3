#!/usr/bin/env bash
# Prints Forehand's speed and memory figures (not a test):
#  1. Google Benchmark: sim step, helm decision and the whole alpha mission in-process
#     (sim_s_per_wall_s), measured in one run; the density counter, exact vs stepped;
#  2. peak RSS of `forehand run` (whole process) and of each app process under `forehand launch`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
build/bin/bench_alpha --benchmark_min_time=1
build/bin/bench_density
build/bin/bench_helm
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
/usr/bin/env time -f "forehand run alpha (1500 s): peak RSS %M KiB, wall %e s" \
  build/bin/forehand run missions/alpha.yaml --out "$out/run" -q > /dev/null
build/bin/forehand launch missions/alpha.yaml --warp 20 --duration 300 --out "$out/launch" -q > /dev/null
python3 - "$out/launch/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for name, a in sorted(s["apps"].items()):
    print(f"forehand launch alpha, warp 20: {name:12s} peak RSS {a['peak_rss_mib']:.1f} MiB")
PY
