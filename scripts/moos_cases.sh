#!/usr/bin/env bash
# The README's textbook MOOS cases (missions/moos/): runs the three missions on the in-process host
# through their scenario tests (tests/scenarios/moos_cases_test.cpp computes and asserts the figures
# from each run's log), prints the figures table and the sim/PID timing measurement
# (tests/unit/marine/loop_timing_test.cpp), and draws the cases with forehand plot into docs/.
#   scripts/moos_cases.sh            print the figures, redraw docs/moos_*.svg
#   scripts/moos_cases.sh --check    also fail unless every table row printed is in README.md
set -euo pipefail
cd "$(dirname "$0")/.."
check=${1:-}
scripts/setup.sh forehand unit_tests > /dev/null
RUNS=build/moos_cases
rm -rf "$RUNS"
mkdir -p "$RUNS"
out=$(FOREHAND_MOOS_RUNS="$PWD/$RUNS" build/bin/unit_tests --gtest_filter='MoosCases.*:LoopTiming.*' 2>&1) || {
  echo "$out" >&2
  echo "moos_cases: a scenario test failed; no figures" >&2
  exit 1
}
echo "Textbook MOOS cases, $(date -u +%Y-%m-%d), this 2-core machine (in-process host: deterministic, not load-sensitive)"
echo
echo "| case | figure | value |"
echo "|---|---|---|"
echo "$out" | sed -n 's/^MOOS-CASE | \(.*\) | \(.*\) | \(.*\) |$/| \1 | \2 | \3 |/p'
echo
echo "Sim/PID timing, the heading step 90 -> 180 at 2 m/s with the sim and PID coupled directly:"
echo
echo "| the PID steers by | time 90 -> 170 | overshoot |"
echo "|---|---|---|"
echo "$out" | sed -n 's/^LOOP-TIMING | \(.*\) | \(.*\) | \(.*\) |$/| \1 | \2 | \3 |/p'
echo
plot() { build/bin/forehand plot "$@" | sed 's/^/  /'; }
echo "Plots:"
plot "$RUNS/heading_step" henry:NAV.heading henry:DESIRED.heading \
  --title "heading step 90 -> 180 at 2 m/s (missions/moos/heading_step.yaml)" -o docs/moos_heading_step.svg
plot "$RUNS/speed_step" henry:NAV.speed henry:DESIRED.speed \
  --title "speed step 4 -> 1 -> 4 m/s (missions/moos/speed_step.yaml)" -o docs/moos_speed_step.svg
plot "$RUNS/waypoint_loop" henry:NAV.heading henry:NAV.speed --to 330 \
  --title "waypoint loop at 2 m/s (missions/moos/waypoint_loop.yaml)" -o docs/moos_waypoint_loop.svg
if [ "$check" = --check ]; then
  missing=0
  while IFS= read -r row; do
    grep -qxF -- "$row" README.md || { echo "moos_cases: not in README.md: $row" >&2; missing=1; }
  done < <(echo "$out" | sed -n 's/^\(MOOS-CASE\|LOOP-TIMING\) | \(.*\) | \(.*\) | \(.*\) |$/| \2 | \3 | \4 |/p')
  [ "$missing" = 0 ] && echo "README.md holds every row"
  exit "$missing"
fi
