#!/usr/bin/env bash
# Prints the helm benchmark (bench_helm) of this tree beside that of an earlier revision, measured
# in the same run: the two builds alternate ROUNDS times, and the table gives CPU microseconds per
# helm iteration of each and their ratio, so a speed claim is a ratio against a baseline measured
# with it, never against an old number.
#   scripts/bench_helm_vs.sh REV [ROUNDS]     e.g. scripts/bench_helm_vs.sh eb25199 3
# REV is checked out as a git worktree under build/ and built there (bench_helm only).
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:?usage: scripts/bench_helm_vs.sh REV [ROUNDS]}
rounds=${2:-3}
scripts/setup.sh >/dev/null
base="build/rev-$(git rev-parse --short "$rev")"
if [ ! -d "$base/src" ]; then
  git worktree add --detach "$base/src" "$rev" >/dev/null
fi
echo "building bench_helm at $rev in $base ..." >&2
cmake -S "$base/src" -B "$base/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOREHAND_WERROR=OFF >/dev/null
cmake --build "$base/build" -j2 --target bench_helm >/dev/null
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
for i in $(seq "$rounds"); do
  for side in old new; do
    bin=build/bin/bench_helm; [ "$side" = old ] && bin="$base/build/bin/bench_helm"
    "$bin" --benchmark_min_time=2 --benchmark_format=json > "$out/$side-$i.json" 2>/dev/null
  done
done
python3 - "$out" "$rev" "$rounds" <<'PY'
import json, sys
out, rev, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
def cpu(side):
    runs = {}
    for i in range(1, rounds + 1):
        for b in json.load(open(f"{out}/{side}-{i}.json"))["benchmarks"]:
            runs.setdefault(b["name"], []).append(b["cpu_time"])
    return runs
old, new = cpu("old"), cpu("new")
print(f"| helm configuration | {rev} (CPU us per iteration) | this tree | this / {rev} |")
print("|---|---|---|---|")
for name in new:
    o, n = old.get(name, []), new[name]
    rng = lambda xs: f"{min(xs):.1f}-{max(xs):.1f}" if xs else "-"
    ratio = f"{(sum(n) / len(n)) / (sum(o) / len(o)):.2f} x" if o else "-"
    print(f"| {name} | {rng(o)} | {rng(n)} | {ratio} |")
PY
