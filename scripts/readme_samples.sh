#!/usr/bin/env bash
# Regenerates the README's sample outputs from real runs and prints them, so the README is
# updated from what the commands print, not from memory. runs/b6 is the README's example run
# directory; this script remakes it.
#   scripts/readme_samples.sh        (builds forehand first if build/bin/forehand is missing)
set -euo pipefail
cd "$(dirname "$0")/.."
F=build/bin/forehand
[ -x "$F" ] || scripts/setup.sh apps
mkdir -p runs
rm -rf runs/b6
sample() {  # sample "TITLE" CMD...: the command line, its output and its exit code
  echo "---- $1"
  echo "\$ ${*:2}"
  local rc=0
  "${@:2}" || rc=$?
  echo "(exit $rc)"
  echo
}
"$F" run missions/thesis/batch6_density.yaml --duration 900 --out runs/b6 -q > /dev/null
sample "batch 6, density group, 900 s: the logged tally" "$F" encounters runs/b6
sample "the same run, recomputed with 40 / 10 / 3" \
  "$F" encounters runs/b6 --encounter-range 40 --near-miss-range 10 --collision-range 3
sample "the same run, recomputed with its own ranges 70 / 15 / 5" \
  "$F" encounters runs/b6 --encounter-range 70 --near-miss-range 15 --collision-range 5
sample "terse, ownship only" "$F" encounters runs/b6 --ownship nelson --terse
