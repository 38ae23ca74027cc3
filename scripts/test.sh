#!/usr/bin/env bash
# Installs, builds (warnings are errors) and runs every test with CTest, but the long ones
# (label "long": scripts/long_tests.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure -j2 -LE long "$@"
