#!/usr/bin/env bash
# CPU and wall time of thesis batch 6 with the build of another revision (BASE) and with this
# checkout's, alternating ROUNDS times in one run, so a speed change is a ratio measured side by
# side; then whether the two builds' runs.csv are identical (they must be, for a change that is
# only about speed). BASE is built in a git worktree under build-compare/ (with ccache when set).
#   scripts/compare_builds.sh BASE [RUNS_PER_GROUP] [ROUNDS]     default 4 runs per group, 2 rounds
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:?usage: scripts/compare_builds.sh BASE_REVISION [RUNS_PER_GROUP] [ROUNDS]}
runs=${2:-4}
rounds=${3:-2}
scripts/setup.sh forehand > /dev/null
tree=build-compare/$(git rev-parse --short "$base")
if [ ! -d "$tree" ]; then
  git worktree add -q --detach "$tree" "$base"
fi
(cd "$tree" && scripts/setup.sh forehand > /dev/null)
work=$(mktemp -d -p "${TMPDIR:-/tmp}" compare_builds.XXXX)
trap 'rm -rf "$work"' EXIT
echo "thesis batch 6, $runs run(s) per group, --jobs 2 --drop-logs, $rounds round(s): $(git rev-parse --short "$base") against $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (with uncommitted changes)'); $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores"
printf "%-8s %5s %9s %12s\n" build round "wall s" "CPU s/run"
declare -A cpu wall
for b in base head; do cpu[$b]=0; wall[$b]=0; done
for ((r = 1; r <= rounds; r++)); do
  for b in base head; do
    bin=build/bin/forehand; [ "$b" = base ] && bin=$tree/build/bin/forehand
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$bin" batch missions/experiments/batch6.yaml --runs "$runs" --jobs 2 \
      --drop-logs -q --out "$work/$b.$r" > /dev/null 2> "$work/err" || { cat "$work/err" >&2; exit 1; }
    read -r e u s < "$work/time"
    per=$(python3 -c "print(($u + $s) / (2 * $runs))")
    printf "%-8s %5d %9.1f %12.2f\n" "$b" "$r" "$e" "$per"
    cpu[$b]=$(python3 -c "print(${cpu[$b]} + $per)")
    wall[$b]=$(python3 -c "print(${wall[$b]} + $e)")
  done
done
python3 -c "print(f'base / head: CPU per run {${cpu[base]} / ${cpu[head]}:.2f}x, wall {${wall[base]} / ${wall[head]}:.2f}x')"
if cmp -s "$work/base.1/runs.csv" "$work/head.1/runs.csv"; then echo "runs.csv: identical"; else echo "runs.csv: DIFFERENT"; fi
