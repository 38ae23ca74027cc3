#!/usr/bin/env bash
# Thesis batch 6 through a one-node Slurm cluster (started here, in its own network namespace, and
# stopped again: tests/integration/slurm_cluster.sh) next to the local forked runner, same build,
# same runs, --drop-logs, both 2 runs at a time: prints each one's wall time and throughput per
# round, and checks that both give the same rows. Rounds alternate which runner goes first, so a
# neighbour's load that comes or goes shows up as a difference between rounds. Needs root (slurmd).
#   scripts/bench_slurm.sh [RUNS_PER_GROUP] [CHUNK] [ROUNDS]   default 3 runs per group (6 runs), 1 run per task, 2 rounds
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "bench_slurm: needs root (slurmd runs the jobs)" >&2; exit 1; }
  scripts/setup.sh forehand > /dev/null
  exec unshare -n env FOREHAND_IN_NETNS=1 bash "$0" "$@"
fi
runs=${1:-3}
chunk=${2:-1}
rounds=${3:-2}
source tests/integration/slurm_cluster.sh
work=$(mktemp -d -p "${TMPDIR:-/tmp}" bench_slurm.XXXX)
trap 'slurm_stop; rm -rf "$work"' EXIT
slurm_start "$work/cluster"
F=$PWD/build/bin/forehand
E=$PWD/missions/experiments/batch6.yaml
n=$((2 * runs))
echo "thesis batch 6, $runs run(s) per group ($n runs), 2 at a time, $chunk run(s) per Slurm task; $(date -u +%Y-%m-%d) on this" \
  "$(nproc)-core machine, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start (shared with other builds today: load-sensitive)"
# One runner once: prints "NAME WALL_S CPU_S_PER_RUN PEAK_RSS_MIB".
one() {
  local name=$1 out=$work/$1-$2 t0 t1
  rm -rf "$out"
  t0=$EPOCHREALTIME
  if [ "$name" = local ]; then
    "$F" batch "$E" --runs "$runs" --jobs 2 --drop-logs -q --out "$out" > "$out.txt" 2>&1 || { cat "$out.txt" >&2; exit 1; }
  else  # one CPU per task, as many tasks at once as the node has CPUs (2)
    "$F" batch "$E" --runs "$runs" --drop-logs -q --slurm --wait --chunk "$chunk" --out "$out" > "$out.txt" 2>&1 || { cat "$out.txt" >&2; exit 1; }
  fi
  t1=$EPOCHREALTIME
  python3 - "$name" "$t0" "$t1" "$out" <<'PY'
import glob, json, sys
p = [json.load(open(f)) for f in glob.glob(f"{sys.argv[4]}/runs/*/perf.json")]
print(sys.argv[1], float(sys.argv[3]) - float(sys.argv[2]), sum(x["cpu_s"] for x in p) / len(p), max(x["max_rss_kib"] for x in p) / 1024)
PY
}
for ((r = 1; r <= rounds; r++)); do
  if ((r % 2)); then order=(local slurm); else order=(slurm local); fi
  for name in "${order[@]}"; do one "$name" "$r" >> "$work/results"; done
  cmp -s "$work/local-$r/runs.csv" "$work/slurm-$r/runs.csv" || { echo "bench_slurm: runs.csv differs between the runners" >&2; exit 1; }
done
python3 - "$n" "$work/results" <<'PY'
import sys
n = int(sys.argv[1])
sim = 11000.0 * n  # batch 6 runs are 11000 simulated s
rows = [l.split() for l in open(sys.argv[2])]
label = {"local": "local runner (--jobs 2)", "slurm": "Slurm job array (2 CPUs)"}
tot = {"local": 0.0, "slurm": 0.0}
for i, (name, wall, cpu, rss) in enumerate(rows):
    wall, cpu, rss = float(wall), float(cpu), float(rss)
    tot[name] += wall
    print(f"round {i // 2 + 1}: {label[name]:26s} {wall:7.1f} s wall  {n / wall * 3600:6.0f} runs/h  {sim / wall:6.0f} simulated s per wall s  "
          f"{cpu:5.1f} CPU s per run  peak RSS {rss:.0f} MiB")
print(f"Slurm / local wall over all rounds: {tot['slurm'] / tot['local']:.2f}x (same rows every round: runs.csv identical)")
PY
du -sh "$work/slurm-1/runs" | awk '{print "Slurm batch folder with --drop-logs (rows, summaries, missions, the apps output per run): " $1}'
