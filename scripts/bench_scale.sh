#!/usr/bin/env bash
# The N-vessel cost curve on the in-process host (issue 18 item 4): for each N a generated
# traffic mission (`forehand mission traffic --vessels N`), run for a fixed simulated time under
# /usr/bin/time -v; prints CPU seconds per simulated second, peak RSS, and the exponent k of
# CPU ~ N^k fitted by least squares on log-log. Bigger N run shorter (the figures are per
# simulated second), so the whole script takes a few minutes on 2 cores. It prints, it asserts
# nothing: the figures move with the machine's load.
#   scripts/bench_scale.sh                 N = 10 30 100 300 1000, seed 1
#   scripts/bench_scale.sh 10 100 1000     other N (each >= 2; duration from the table below)
#   SEED=3 scripts/bench_scale.sh          another layout
set -euo pipefail
cd "$(dirname "$0")/.."
ns=("$@")
((${#ns[@]})) || ns=(10 30 100 300 1000)
seed=${SEED:-1}
scripts/setup.sh apps >/dev/null
F=build/bin/forehand
work=$(mktemp -d -p "${TMPDIR:-/tmp}" bench_scale.XXXX)
trap 'rm -rf "$work"' EXIT

# Simulated seconds per N: about 10-40 CPU seconds each on this machine.
duration_for() {
  local n=$1
  if ((n <= 30)); then echo 600; elif ((n <= 100)); then echo 300; elif ((n <= 300)); then echo 200; else echo 120; fi
}

# One value of /usr/bin/time -v's report, by its label.
field() { sed -n "s/^[[:space:]]*$1: //p" "$2"; }

echo "bench_scale: in-process host, traffic missions (seed $seed, one vessel per 400 m x 400 m), $(git rev-parse --short HEAD 2>/dev/null || echo '?'), $(nproc) cores"
echo "started $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
printf "%6s %7s %8s %8s %12s %16s %14s %10s\n" N "sim s" "wall s" "CPU s" "CPU s/sim s" "CPU ms/vessel/s" "peak RSS MiB" encounters
rows="$work/rows"
: > "$rows"
for n in "${ns[@]}"; do
  d=$(duration_for "$n")
  "$F" mission traffic --vessels "$n" --seed "$seed" --duration "$d" -o "$work/traffic$n.yaml" > /dev/null
  /usr/bin/time -v -o "$work/time$n" "$F" run "$work/traffic$n.yaml" --out "$work/run$n" -q > "$work/out$n" 2>&1 ||
    { cat "$work/out$n" >&2; echo "bench_scale: the run of N = $n failed (above)" >&2; exit 1; }
  user=$(field "User time (seconds)" "$work/time$n")
  sys=$(field "System time (seconds)" "$work/time$n")
  rss_kb=$(field "Maximum resident set size (kbytes)" "$work/time$n")
  wall=$(python3 - "$(field 'Elapsed (wall clock) time (h:mm:ss or m:ss)' "$work/time$n")" <<'PY'
import sys
parts = [float(p) for p in sys.argv[1].split(":")]
print(f"{sum(p * 60 ** i for i, p in enumerate(reversed(parts))):.1f}")
PY
)
  encounters=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['encounters']['encounters'])" "$work/run$n/summary.json")
  python3 - "$n" "$d" "$wall" "$user" "$sys" "$rss_kb" "$encounters" <<'PY' | tee -a "$rows"
import sys
n, d, wall, user, sys_s, rss_kb, enc = sys.argv[1:]
n, d, cpu = int(n), float(d), float(user) + float(sys_s)
print(f"{n:6d} {d:7.0f} {float(wall):8.1f} {cpu:8.1f} {cpu / d:12.4f} {1000 * cpu / d / n:16.3f} {int(rss_kb) / 1024:14.0f} {int(enc):10d}")
PY
  rm -rf "$work/run$n"  # the logs of 1000 vessels are hundreds of MB
done
python3 - "$rows" <<'PY'
import math, sys
rows = [line.split() for line in open(sys.argv[1]) if line.strip()]
xs = [math.log(float(r[0])) for r in rows]
ys = [math.log(float(r[4])) for r in rows]
if len(rows) < 2:
    print("fitted exponent: needs two N or more")
else:
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    k = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    print(f"fitted exponent of CPU per simulated second vs N (least squares, log-log): {k:.2f}  (1 = linear, 2 = every pair)")
PY
echo "finished $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
