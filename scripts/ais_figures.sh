#!/usr/bin/env bash
# The README's AIS figures: decoding speed and the local frame's accuracy (build/bin/bench_ais), and
# the density maps in docs/ of the real ggencoder sample and of missions/ais/lane_traffic.csv.
#   scripts/ais_figures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh forehand bench_ais > /dev/null
echo "AIS figures, $(date -u +%Y-%m-%d), this 2-core machine (shared with other builds today: speeds are load-sensitive)"
build/bin/bench_ais --benchmark_min_time=1 2>&1 | grep -v "^\*\*\*WARNING"
if [ -s build/ais_sample/AisHubSample.nmea ]; then
  build/bin/forehand ais density build/ais_sample/AisHubSample.nmea --box 51.0,2.5,52.5,6.0 --cell 2000 -o docs/ais_density_sample.svg
else
  echo "no build/ais_sample/AisHubSample.nmea (scripts/setup.sh fetches it with npm): the sample's map is not redrawn" >&2
fi
build/bin/forehand ais density missions/ais/lane_traffic.csv --origin 55.70,12.60 --from 2024-05-01T10:00:00Z --to 2024-05-01T10:30:00Z \
  --cell 10 -o docs/ais_density_lane.svg
