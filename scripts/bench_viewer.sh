#!/usr/bin/env bash
# The live viewer's costs, printed (never asserted): its CPU, frames and bytes per second per page
# at warp 10 for the five-vessel launch and for the shoreside bus traffic of 5 and 50 vessels, and
# the page's frame rate in headless Chromium with 50 vessels and ~10,000 trail points.
#   scripts/bench_viewer.sh [SECONDS]           wall seconds per measurement (default 20); about 3 minutes
#   scripts/bench_viewer.sh SECONDS profile     where the 50-vessel viewer's CPU goes (perf, Debian linux-perf)
#   scripts/bench_viewer.sh SECONDS profileN    the same with the bus traffic of N vessels
# Runs in a network namespace of its own (LCM udpm over its loopback), like the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then
  scripts/setup.sh apps bench_viewer_load > /dev/null
  exec unshare -rn env FOREHAND_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up
ip route add 224.0.0.0/4 dev lo
work=$(mktemp -d -p "${TMPDIR:-/tmp}" bench_viewer.XXXX)
trap 'rm -rf "$work"' EXIT
python3 scripts/bench_viewer.py "$PWD/build/bin" "$PWD" "$work" "${1:-20}" "${2:-}"
