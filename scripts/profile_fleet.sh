#!/usr/bin/env bash
# Where the live five-vessel mission's CPU goes (issue 18 item 3): launches missions/fleet/five.yaml
# (30 processes over LCM udpm and Cyclone DDS, in a network namespace of its own) at WARP and,
# after a warm-up, measures for SECONDS wall seconds
#   - per app kind: processes, CPU (user and kernel) in cores and in CPU ms per mission second,
#   - the system calls of one process of each vessel app kind (strace -c, 3 s each, after the CPU window),
#   - perf's self time over all the mission's processes, by library and by symbol.
# Printed, not asserted.
#   scripts/profile_fleet.sh [WARP] [SECONDS]     default warp 30, 15 s
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh
warp=${1:-30}
secs=${2:-15}
for tool in perf strace; do
  command -v "$tool" > /dev/null || { echo "profile_fleet: needs $tool (apt-get install linux-perf strace)" >&2; exit 1; }
done
out=$(mktemp -d); trap 'pkill -f "$out/run" 2> /dev/null || true; rm -rf "$out"' EXIT
sed 's/start_deployed: false/start_deployed: true/' missions/fleet/five.yaml > "$out/five.yaml"
mission_s=$(python3 -c "print(int($warp * ($secs + 40)))")
build/bin/forehand launch "$out/five.yaml" --warp "$warp" --duration "$mission_s" --out "$out/run" -q > "$out/launch.log" 2>&1 &
sleep 8
pids=$(pgrep -f -- "$out/run" | paste -sd, -)
[ -n "$pids" ] || { echo "profile_fleet: the launch did not start:" >&2; cat "$out/launch.log" >&2; exit 1; }
echo "five.yaml at warp $warp, $secs s measured; $(date -u +%Y-%m-%d) on $(nproc) cores"
perf record -q -F 499 -g -p "$pids" -o "$out/perf.data" -- sleep "$secs" > /dev/null 2>&1 &
perf_pid=$!
python3 - "$pids" "$secs" "$warp" <<'PY'
import collections, sys, time
pids, secs, warp = [int(p) for p in sys.argv[1].split(",")], float(sys.argv[2]), float(sys.argv[3])
def snap():
    out = {}
    for p in pids:
        try:
            st = open(f"/proc/{p}/stat").read()
            f = st[st.rindex(")") + 2:].split()
            out[p] = (st[st.index("(") + 1:st.rindex(")")], int(f[11]), int(f[12]))
        except OSError:
            pass
    return out
a, t0 = snap(), time.time()
time.sleep(secs)
b, dt = snap(), time.time() - t0
kinds = collections.defaultdict(lambda: [0, 0.0, 0.0])
for p, (comm, u, k) in b.items():
    if p in a:
        kinds[comm][0] += 1
        kinds[comm][1] += (u - a[p][1]) / 100 / dt
        kinds[comm][2] += (k - a[p][2]) / 100 / dt
print(f"{'app':18} {'procs':>5} {'cores':>7} {'user':>7} {'kernel':>7} {'CPU ms per mission s, per process':>34}")
total = 0
for comm, (n, u, k) in sorted(kinds.items(), key=lambda x: -(x[1][1] + x[1][2])):
    total += u + k
    print(f"{comm:18} {n:5d} {u + k:7.3f} {u:7.3f} {k:7.3f} {1000 * (u + k) / warp / n:34.2f}")
print(f"{'all':18} {sum(v[0] for v in kinds.values()):5d} {total:7.3f}")
PY
wait "$perf_pid" || true
echo
echo "system calls in 3 s, one process of each vessel app kind (vessel abe; strace -c):"
for app in sim pid helm density bridge; do
  p=$(pgrep -f -- "forehand-$app .*$out/run" | head -1 || true)
  [ -n "$p" ] || continue
  timeout 3 strace -c -f -p "$p" 2> "$out/strace.$app" > /dev/null || true
  printf "  %-8s" "$app"
  awk '$NF ~ /^[a-z_0-9]+$/ && $4 ~ /^[0-9]+$/ && $NF != "total" {printf " %s %s,", $NF, $4}' "$out/strace.$app" | sed 's/,$//'
  echo
done
echo
echo "perf self time over the mission's processes, by library (>= 1 %):"
perf report -i "$out/perf.data" --stdio --no-children --sort dso --percent-limit 1 2> /dev/null | grep -E '^ +[0-9.]+%' | sed -E 's/ +$//'
echo "... and by symbol (>= 1.5 %):"
perf report -i "$out/perf.data" --stdio --no-children --sort dso,symbol --percent-limit 1.5 2> /dev/null \
  | grep -E '^ +[0-9.]+%' | sed -E 's/\[\.\] |\[k\] //; s/ {2,}/  /g; s/ +$//' | cut -c1-100 | head -15
