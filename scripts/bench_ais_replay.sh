#!/usr/bin/env bash
# CPU of the AIS replay app (forehand-ais) with N recorded ships at warp W on the process host:
# a traffic file of N ships (straight tracks, a report every 10 s, in a 10 km box) replayed by
# a one-vessel mission launched for real (udpm, in a network namespace of its own); each shoreside
# process's CPU is read from /proc over the middle of the run. The comms relay, which receives
# every one of those node reports, is the baseline measured in the same run.
#   scripts/bench_ais_replay.sh [SHIPS] [WARP]     default 1000 ships, warp 10
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/own_netns.sh
ships=${1:-1000}
warp=${2:-10}
work=$(mktemp -d -p "${TMPDIR:-/tmp}" ais_bench.XXXX)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT
export FOREHAND_STATE_DIR="$work/state"
python3 - "$work/traffic.csv" "$ships" <<'PY'
import math, random, sys
out, n = sys.argv[1], int(sys.argv[2])
rng = random.Random(1)
lat0, lon0, m_per_deg = 55.70, 12.60, 111320.0
with open(out, "w") as f:
    f.write("# forehand-traffic 1\n# origin: %.7f,%.7f\nt,mmsi,lat,lon,x,y,sog,cog,heading,name,length\n" % (lat0, lon0))
    for k in range(n):
        x, y = rng.uniform(-5000, 5000), rng.uniform(-5000, 5000)
        cog, sog = rng.uniform(0, 360), rng.uniform(1, 8)
        for i in range(0, 1200, 10):
            xx = x + sog * i * math.sin(math.radians(cog)); yy = y + sog * i * math.cos(math.radians(cog))
            lat = lat0 + yy / m_per_deg; lon = lon0 + xx / (m_per_deg * math.cos(math.radians(lat0)))
            f.write("%d,%d,%.7f,%.7f,%.2f,%.2f,%.3f,%.1f,%.0f,,30\n" % (1714557600 + i, 230000000 + k, lat, lon, xx, yy, sog, cog, cog))
PY
cat > "$work/m.yaml" <<YAML
name: ais_bench
duration: 1000
warp: $warp
shoreside_port: 7680
origin: {lat: 55.70, lon: 12.60}
traffic: {file: traffic.csv}
shoreside:
  comms: {comms_range: 500, critical_range: 30, stale_time: 5}
vessels:
  - name: nelson
    port: 7681
    start: {x: 0, y: 0, heading: 90, speed: 0}
    helm:
      start_deployed: true
      behaviors:
        - {type: waypoint, name: survey, mode: SURVEYING, points: [[3000, 0]], speed: 2}
YAML
build/bin/forehand launch "$work/m.yaml" --duration 1000 --out "$work/run" -q > "$work/launch.txt" 2>&1 &
for _ in $(seq 300); do [ -s "$work/run/launch.json" ] && break; sleep 0.1; done
pid_of() { pgrep -f "forehand-$1 $work/m.yaml" | head -1; }
for _ in $(seq 300); do [ -n "$(pid_of ais)" ] && [ -n "$(pid_of comms)" ] && break; sleep 0.1; done
ais=$(pid_of ais); comms=$(pid_of comms)
[ -n "$ais" ] && [ -n "$comms" ] || { echo "bench_ais_replay: forehand-ais or forehand-comms did not start: $(cat "$work/launch.txt")" >&2; exit 1; }
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
sleep 10  # past the start (loading the traffic file)
a0=$(ticks "$ais"); c0=$(ticks "$comms"); t0=$(date +%s.%N)
sleep 30
a1=$(ticks "$ais"); c1=$(ticks "$comms"); t1=$(date +%s.%N)
hz=$(getconf CLK_TCK)
python3 - "$a0" "$a1" "$c0" "$c1" "$t0" "$t1" "$hz" "$ships" "$warp" <<'PY'
import sys, time
a0, a1, c0, c1, t0, t1, hz = map(float, sys.argv[1:8])
ships, warp = int(sys.argv[8]), float(sys.argv[9])
wall = t1 - t0
ais = 100 * (a1 - a0) / hz / wall
comms = 100 * (c1 - c0) / hz / wall
print(f"AIS replay, {time.strftime('%Y-%m-%d')}, this 2-core machine (shared with other builds: load-sensitive):")
print(f"  {ships} recorded ships at warp {warp:g} ({2 * ships * warp:.0f} node reports a wall second), {wall:.0f} s measured")
print(f"  forehand-ais   {ais:5.1f} % of a core")
print(f"  forehand-comms {comms:5.1f} % of a core (baseline: receives every one of those reports)   ratio ais/comms {ais / comms if comms else float('nan'):.2f}")
PY
build/bin/forehand stop "$work/m.yaml" > /dev/null 2>&1 || true
