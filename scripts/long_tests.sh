#!/usr/bin/env bash
# The long property tests (CTest label "long"), left out of scripts/test.sh to keep the default
# run near 10 minutes: the full 1000-encounter COLREGS stress test (about a minute on the LocalBus).
#   scripts/long_tests.sh            build, then run every "long" test
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure -j2 -L long "$@"
