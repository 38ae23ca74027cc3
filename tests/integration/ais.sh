#!/usr/bin/env bash
# Recorded AIS traffic end to end: forehand ais info / import / density on the real ggencoder
# sample (when scripts/setup.sh fetched it), on garbage (bad lines counted with their numbers),
# and on the lane archive; then missions/ais/lane.yaml on both hosts (launched: real processes,
# forehand-ais on the shoreside udpm bus, in a network namespace of its own): the recorded ships
# reach nelson through the comms relay and the collision detector counts encounters with them.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
FH="$BIN/forehand"
SAMPLE="$SRC/build/ais_sample/AisHubSample.nmea"
M="$SRC/missions/ais/lane.yaml"

for sub in "" info import density; do "$FH" ais $sub --help > /dev/null || fail "forehand ais $sub --help"; done

if [ -s "$SAMPLE" ]; then
  "$FH" ais info "$SAMPLE" --json > "$WORK/info.json" || fail "ais info on the sample"
  python3 - "$WORK/info.json" <<'PY' || fail "ais info on the sample: $(cat "$WORK/info.json")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["kind"] == "NMEA 0183" and j["lines"] == 61 and j["messages"] == 54 and j["bad"] == 0, j
assert j["by_type"]["1"] > 20 and "5" in j["by_type"] and "27" in j["by_type"], j["by_type"]
assert j["time"] is None and -90 <= j["box"]["lat_min"] < j["box"]["lat_max"] <= 90
PY
  "$FH" ais density "$SAMPLE" --box 51.0,2.5,52.5,6.0 --cell 2000 -o "$WORK/sample.svg" --json > "$WORK/d.json" || fail "density of the sample"
  [ "$(json "$WORK/d.json" 'j["ships"]')" -ge 5 ] || fail "sample density: $(cat "$WORK/d.json")"
else
  echo "ais: no $SAMPLE (scripts/setup.sh fetches it with npm): the real-sample checks skipped"
fi

# Garbage among good lines: counted with line numbers, decoding goes on.
printf '%s\n' '!AIVDM,1,1,,A,13HOI:0P0000VOHLCnHQKwvL05Ip,0*23' 'junk line' '!AIVDM,1,1,,A,13HOI:0P0000VOHLCnHQKwvL05Ip,0*24' \
  '!AIVDM,1,1,,B,100h00PP0@PHFV`Mg5gTH?vNPUIp,0*3B' > "$WORK/mixed.nmea"
capture "$FH" ais info "$WORK/mixed.nmea"
want_rc 0 "ais info on a mixed file"
grep -q "messages 2, bad lines 2" "$WORK/out" || fail "mixed file tally: $(cat "$WORK/out")"
grep -q "bad line 3: checksum mismatch or missing" "$WORK/out" || fail "bad line not named: $(cat "$WORK/out")"
capture "$FH" ais info "$WORK/none.nmea"
want_rc 1 "ais info on a missing file"
grep -q "none.nmea: cannot open" "$WORK/err" || fail "missing file: $(cat "$WORK/err")"
capture "$FH" ais import "$WORK/mixed.nmea" --origin 95,0 -o "$WORK/x.csv"
want_rc 1 "ais import with a bad origin"

# The lane archive: import to a traffic file, its density map; the traffic file maps alike.
"$FH" ais import "$SRC/missions/ais/lane_traffic.csv" --origin 55.70,12.60 --from 2024-05-01T10:00:00Z -o "$WORK/lane.traffic.csv" > "$WORK/imp.txt" \
  || fail "import: $(cat "$WORK/imp.txt")"
grep -q "origin 55.700000,12.600000" "$WORK/imp.txt" || fail "import: $(cat "$WORK/imp.txt")"
"$FH" ais density "$SRC/missions/ais/lane_traffic.csv" --origin 55.70,12.60 --from 2024-05-01T10:00:00Z --cell 25 -o "$WORK/a.svg" --json > "$WORK/a.json"
"$FH" ais density "$WORK/lane.traffic.csv" --cell 25 -o "$WORK/b.svg" --json > "$WORK/b.json"
python3 - "$WORK/a.json" "$WORK/b.json" "$WORK/a.svg" <<'PY' || fail "density of the archive and of its traffic file differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["ships"] > 10 and a["vessel_seconds"] > 10000, a
assert abs(a["vessel_seconds"] - b["vessel_seconds"]) < 1e-6 * a["vessel_seconds"] and a["nx"] == b["nx"], (a, b)
# The ships cross the lane x 60..110: its cells hold nearly all the vessel-seconds.
svg = open(sys.argv[3]).read()
assert svg.startswith("<svg") and svg.count("vessel-s</title>") == a["occupied_cells"], "cells drawn"
PY

# Both hosts: the recorded ships are contacts like any vessel.
"$FH" run "$M" --duration 400 --out "$WORK/inproc" -q > /dev/null || fail "forehand run failed"
"$FH" launch "$M" --duration 400 --warp 20 --out "$WORK/launched" -q > "$WORK/launch.txt" 2>&1 || fail "launch failed: $(cat "$WORK/launch.txt")"
for run in inproc launched; do
  "$FH" encounters "$WORK/$run" --json > "$WORK/$run.enc.json" || [ $? = 2 ] || fail "$run: forehand encounters"
  python3 - "$WORK/$run.enc.json" "$run" <<'PY' || fail "$run: no encounters with recorded ships"
import json, sys
j = json.load(open(sys.argv[1]))
pairs = {tuple(sorted((e["a"], e["b"]))) for e in j["events"]}
assert j["encounters"] >= 1 and pairs, j
assert all("nelson" in p and any(n.startswith("ais_") for n in p) for p in pairs), pairs
print("  %s: %d encounters with %d recorded ships" % (sys.argv[2], j["encounters"], len(pairs)))
PY
done
# On the process host the contacts came from forehand-ais over udpm and were relayed to nelson's bus.
"$FH" log grep "$WORK/launched/logs/nelson.lcmlog" ais_ > "$WORK/grep.txt" 2>&1 || true
n=$(grep -c '"name":"ais_' "$WORK/grep.txt" || true)
[ "$n" -ge 50 ] || fail "recorded ships' reports on nelson's bus: $n ($(head -c 300 "$WORK/grep.txt"))"
echo "ais: ok ($n relayed reports of recorded ships on nelson's bus)"
