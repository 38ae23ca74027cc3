#!/usr/bin/env bash
# Thesis batch 6 through a one-node Slurm cluster (started here, in its own network namespace, and
# stopped again: tests/integration/slurm_cluster.sh) next to the local forked runner, same build,
# same runs, --drop-logs: prints each one's wall time and throughput, and checks that both give the
# same rows. Needs root (slurmd).
#   scripts/bench_slurm.sh [RUNS_PER_GROUP] [CHUNK]    default 3 runs per group (6 runs), 1 run per task
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "bench_slurm: needs root (slurmd runs the jobs)" >&2; exit 1; }
  scripts/setup.sh forehand > /dev/null
  exec unshare -n env FOREHAND_IN_NETNS=1 bash "$0" "$@"
fi
runs=${1:-3}
chunk=${2:-1}
source tests/integration/slurm_cluster.sh
work=$(mktemp -d -p "${TMPDIR:-/tmp}" bench_slurm.XXXX)
trap 'slurm_stop; rm -rf "$work"' EXIT
slurm_start "$work/cluster"
F=$PWD/build/bin/forehand
E=$PWD/missions/experiments/batch6.yaml
n=$((2 * runs))
echo "thesis batch 6, $runs run(s) per group ($n runs), 2 at a time; $(date -u +%Y-%m-%d) on this $(nproc)-core machine (shared with other builds today: load-sensitive)"
t0=$(date +%s.%N)
"$F" batch "$E" --runs "$runs" --jobs 2 --drop-logs -q --out "$work/local" > "$work/local.txt" 2>&1 || { cat "$work/local.txt" >&2; exit 1; }
t1=$(date +%s.%N)
# Slurm: one CPU per task, as many tasks at once as the node has CPUs (2), CHUNK runs per task.
"$F" batch "$E" --runs "$runs" --drop-logs -q --slurm --wait --chunk "$chunk" --out "$work/slurm" > "$work/slurm.txt" 2>&1 ||
  { cat "$work/slurm.txt" >&2; exit 1; }
t2=$(date +%s.%N)
cmp -s "$work/local/runs.csv" "$work/slurm/runs.csv" || { echo "bench_slurm: runs.csv differs between the runners" >&2; exit 1; }
python3 - "$t0" "$t1" "$t2" "$n" "$work" <<'PY'
import glob, json, sys
t0, t1, t2, n = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
work = sys.argv[5]
sim = 11000.0 * n  # batch 6 runs are 11000 simulated s
def perf(d):
    p = [json.load(open(f)) for f in glob.glob(f"{work}/{d}/runs/*/perf.json")]
    return sum(x["cpu_s"] for x in p) / len(p), max(x["max_rss_kib"] for x in p) / 1024
for name, wall, d in (("local runner (--jobs 2)", t1 - t0, "local"), ("Slurm job array (2 CPUs)", t2 - t1, "slurm")):
    cpu, rss = perf(d)
    print(f"{name:26s} {wall:7.1f} s wall  {n / wall * 3600:6.0f} runs/h  {sim / wall:6.0f} simulated s per wall s  "
          f"{cpu:5.1f} CPU s per run  peak RSS {rss:.0f} MiB")
print(f"Slurm / local wall: {(t2 - t1) / (t1 - t0):.2f}x (same rows: runs.csv identical)")
PY
du -sh "$work/slurm/runs" | awk '{print "batch folder with --drop-logs (rows, summaries, missions, per-run logs of the apps): " $1}'
