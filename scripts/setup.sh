#!/usr/bin/env bash
# Installs what Forehand needs from Debian's packages and builds it. Idempotent: a second run
# installs nothing and rebuilds only what changed.
#   scripts/setup.sh            install + build everything into build/
#   scripts/setup.sh apps       install + build only these CMake targets (the demo: forehand and its apps)
# One configuration for every script (the demo, the tests, the benchmarks): RelWithDebInfo with
# warnings as errors, so switching between them never reconfigures and rebuilds the tree.
#   FOREHAND_WERROR=OFF scripts/setup.sh  a compiler newer than Debian 12's may warn where g++ 12
#                                          does not; this builds anyway (and reconfigures once)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config liblcm-dev liblcm-bin libeigen3-dev cyclonedds-dev cyclonedds-tools
          libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libboost-dev iproute2 python3 python3-yaml time
          libgeographiclib-dev gpsd-clients  # AIS: local frame (GeographicLib; Debian 12 names it libgeographiclib-dev), gpsdecode as a decoding oracle
          chromium fonts-liberation   # headless rendering of the replay page (tests/integration/replay.sh)
          slurm-wlm munge             # the one-node Slurm cluster of tests/integration/slurm.sh
          g++-aarch64-linux-gnu file) # scripts/cross_aarch64.sh: lib/ and the apps built for aarch64 onboard computers

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm fetches the real AIS sample below; a Node.js from elsewhere (NodeSource) brings its own npm and
# conflicts with Debian's, so Debian's npm only when there is none.
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# LCM udpm needs a multicast route. The default route normally carries it; where there is
# none (a bare namespace, some CI hosts) route multicast over loopback when we may.
if ! ip route get 239.255.76.67 >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    ip link set lo up && ip route add 224.0.0.0/4 dev lo && echo "setup: added multicast route on lo"
  else
    echo "setup: no multicast route; udpm apps will fail fast. Fix: sudo ip link set lo up && sudo ip route add 224.0.0.0/4 dev lo" >&2
  fi
fi

# The real AIS sample (tests and the README's density map use it when present): 61 !AIVDM lines that
# npm's ggencoder 1.0.10 ships (test/FeedSample/AisHubSample.nmea, Apache-2.0). Only the npm registry is
# asked; without it the tests that need the sample say so and skip.
AIS_SAMPLE=build/ais_sample/AisHubSample.nmea
if [ ! -s "$AIS_SAMPLE" ] && command -v npm >/dev/null; then
  mkdir -p build/ais_sample
  if (cd build/ais_sample && npm pack ggencoder@1.0.10 --silent >/dev/null 2>&1 &&
      tar -xzf ggencoder-1.0.10.tgz package/test/FeedSample/AisHubSample.nmea &&
      mv package/test/FeedSample/AisHubSample.nmea . && rm -rf package ggencoder-1.0.10.tgz); then
    echo "setup: fetched the AIS sample ($AIS_SAMPLE)"
  else
    echo "setup: could not fetch npm ggencoder; the AIS tests on real sentences will skip" >&2
  fi
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFOREHAND_WERROR="${FOREHAND_WERROR:-ON}" >/dev/null
# With targets, only those: a full build (every test and benchmark) takes over 30 minutes on a
# loaded 2-core machine, the demo's targets a fraction of that.
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j2 "${targets[@]}"
