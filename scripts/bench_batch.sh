#!/usr/bin/env bash
# Thesis batch 6 at full size (44 + 46 runs of 11000 s) with forehand batch --jobs 2: prints the
# total wall time, simulated seconds per wall and per CPU second, and peak memory per job.
#   scripts/bench_batch.sh [BUILD_DIR] [extra forehand batch options, e.g. --runs 2]
# Results go to a fresh folder under /tmp (removed afterwards unless KEEP=1), so a benchmark
# never resumes an earlier one. Logs are written and then dropped per run (--drop-logs): 90 runs
# would otherwise leave ~100 GB of LCM logs.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
shift || true
out="$(mktemp -d /tmp/forehand-bench-batch.XXXXXX)"
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$build/bin/forehand" batch "$here/missions/experiments/batch6.yaml" --jobs 2 --drop-logs --out "$out/batch6" "$@" | tee "$out/report.txt"
end=$(date +%s.%N)
echo
echo "bench_batch: total wall time $(python3 -c "print(f'{$end - $start:.1f}')") s (target: <= 600 s at full size)"
grep '^Throughput' "$out/report.txt" | sed 's/^/bench_batch: /'
python3 - "$out/batch6" <<'PY'
import glob, json, sys
runs = [json.load(open(p)) for p in glob.glob(sys.argv[1] + "/runs/*/perf.json")]
if runs:
    rss = [r["max_rss_kib"] / 1024 for r in runs]
    cpu = [r["cpu_s"] for r in runs]
    print(f"bench_batch: per run: peak RSS max {max(rss):.1f} MiB, mean {sum(rss) / len(rss):.1f} MiB (target < 256); "
          f"CPU {sum(cpu) / len(cpu):.1f} s mean over {len(runs)} runs")
PY
