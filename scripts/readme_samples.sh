#!/usr/bin/env bash
# Regenerates the README's sample outputs from real runs and prints them, so the README is
# updated from what the commands print, not from memory. runs/b6 is the README's example run
# directory; this script remakes it.
#   scripts/readme_samples.sh           print the samples (builds forehand first if it is missing)
#   scripts/readme_samples.sh --check   also check that README.md shows exactly these outputs
#                                       (exit 1 naming the first sample that differs); CTest runs
#                                       this as integration.readme_samples, in a scratch directory
# FOREHAND_BIN (default build/bin) and FOREHAND_RUNS (default runs) say where the tools are
# and where the run goes.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BIN="${FOREHAND_BIN:-$ROOT/build/bin}"
RUNS="${FOREHAND_RUNS:-runs}"
case "${1:-}" in
  -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
  ""|--check) ;;
  *) echo "readme_samples.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
esac
check=0; [ "${1:-}" = --check ] && check=1
[ -x "$BIN/forehand" ] || scripts/setup.sh apps
mkdir -p "$RUNS"
OUT=$(mktemp -d); trap 'rm -rf "$OUT"' EXIT
# The outputs name the run directory as the README does (runs/b6), wherever FOREHAND_RUNS is.
cd "$RUNS/.."
R="$(basename "$RUNS")/b6"
rm -rf "$R"
sample() {  # sample NAME TITLE CMD...: prints the command, its output and exit code; keeps the output
  local name=$1 title=$2; shift 2
  echo "---- $title"
  echo "\$ forehand ${*:2}"
  local rc=0
  "$@" > "$OUT/$name" || rc=$?
  cat "$OUT/$name"
  echo "(exit $rc)"
  echo
}
F="$BIN/forehand"
"$F" run "$ROOT/missions/thesis/batch6_density.yaml" --duration 900 --out "$R" -q > /dev/null
sample logged "batch 6, density group, 900 s: the logged tally" "$F" encounters "$R"
sample recomputed "the same run, recomputed with 40 / 10 / 3" \
  "$F" encounters "$R" --encounter-range 40 --near-miss-range 10 --collision-range 3
sample own_ranges "the same run, recomputed with its own ranges 70 / 15 / 5" \
  "$F" encounters "$R" --encounter-range 70 --near-miss-range 15 --collision-range 5
sample terse "terse, ownship only" "$F" encounters "$R" --ownship nelson --terse
sample log_info "the channels of its shoreside log" "$F" log info "$R/logs/shoreside.lcmlog"
sample log_csv "its encounter events as CSV (first lines)" "$F" log csv "$R/logs/shoreside.lcmlog" ENCOUNTER --fields a,b,cpa,event_class
[ "$check" = 1 ] || exit 0

# The README's block after "Thesis batch 6, density group, 900 s" is the logged tally line for
# line; its prose quotes the recomputed report's lines and the terse figures (compared with
# runs of spaces folded, since prose wraps).
python3 - "$ROOT/README.md" "$OUT" "$(basename "$RUNS")" <<'PY'
import re, sys, pathlib
readme, out, runs = pathlib.Path(sys.argv[1]).read_text(), pathlib.Path(sys.argv[2]), sys.argv[3]
def got(name):
    return (out / name).read_text().replace(runs + "/b6", "runs/b6")
fold = lambda t: re.sub(r"\s+", " ", t.replace("`", "")).strip()
problems = []
m = re.search(r"^Thesis batch 6, density group, 900 s.*?\n```\n(.*?)```", readme, re.S | re.M)
if not m:
    problems.append("README.md has no block after 'Thesis batch 6, density group, 900 s'")
elif m.group(1) != got("logged"):
    problems.append("the logged tally differs:\n--- README.md\n" + m.group(1) + "--- forehand encounters runs/b6\n" + got("logged"))
text = fold(readme)
recomputed = [l for l in got("recomputed").splitlines() if l.startswith(("Recomputed from", "Encounters:", "Near Misses:", "Collisions:"))]
for line in recomputed:
    quoted = fold(line) if not line.startswith(("Near", "Collisions")) else fold(line.split("(")[0])
    if quoted not in text:
        problems.append("README.md does not quote the recomputed report's line: " + line)
report = lambda name: [l for l in got(name).splitlines()[2:] if not l.startswith("Recomputed from")]
if report("own_ranges") != report("logged"):
    problems.append("recomputing with the run's own ranges does not reproduce the logged tally")
m = re.search(r"^The channels of runs/b6's shoreside log.*?\n```\n(.*?)```", readme, re.S | re.M)
if not m:
    problems.append("README.md has no block after 'The channels of runs/b6's shoreside log'")
elif m.group(1) != got("log_info"):
    problems.append("the log info sample differs:\n--- README.md\n" + m.group(1) + "--- forehand log info\n" + got("log_info"))
m = re.search(r"^Its encounter events as CSV.*?\n```\n(.*?)```", readme, re.S | re.M)
if not m:
    problems.append("README.md has no block after 'Its encounter events as CSV'")
elif not got("log_csv").startswith(m.group(1)):
    problems.append("the log csv sample is not how the CSV starts:\n--- README.md\n" + m.group(1) + "--- forehand log csv\n" + got("log_csv")[:400])
terse = got("terse").strip()
if f"--ownship nelson --terse # {terse} " not in text:
    problems.append(f"README.md's --terse example does not say {terse}")
for p in problems:
    print("readme_samples: " + p, file=sys.stderr)
if problems:
    sys.exit(1)
print("readme_samples: README.md matches what the commands print")
PY
