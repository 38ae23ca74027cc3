#!/usr/bin/env bash
# The density layer of the replay page (forehand replay --density): missions/ais/lane.yaml run on
# the in-process host, its page made with the density of the lane's AIS archive and with the
# density of the run's own node reports. The cells the page carries equal the grid `forehand ais
# density` computes from the same input; in headless Chromium the layer's pixels are there when
# its checkbox is on and gone when it is off (tests/integration/replay_density.py).
source "$(dirname "$0")/lib.sh"
command -v chromium > /dev/null || { echo "SKIP: chromium is not installed (scripts/setup.sh installs it)"; exit 77; }
FH="$BIN/forehand"
ARCHIVE="$SRC/missions/ais/lane_traffic.csv"
"$FH" run "$SRC/missions/ais/lane.yaml" --duration 300 --out "$WORK/run" -q > /dev/null || fail "forehand run"

# The archive's density, in the mission's frame (its origin 55.70, 12.60), and the run's own.
"$FH" replay "$WORK/run" --density "$ARCHIVE" --cell 25 -o "$WORK/archive.html" > "$WORK/replay.out" 2> "$WORK/replay.err" ||
  fail "replay --density ARCHIVE: $(cat "$WORK/replay.err")"
grep -q "density .* cells of 25 m" "$WORK/replay.out" || fail "no density in the summary line: $(cat "$WORK/replay.out")"
"$FH" ais density "$ARCHIVE" --origin 55.70,12.60 --cell 25 -o "$WORK/archive.json" > /dev/null || fail "ais density ARCHIVE"
"$FH" replay "$WORK/run" --density --cell 50 -o "$WORK/own.html" -q 2> "$WORK/own.err" || fail "replay --density: $(cat "$WORK/own.err")"
"$FH" ais density "$WORK/run" --cell 50 -o "$WORK/own.json" > /dev/null || fail "ais density RUN_DIR"
"$FH" ais density "$WORK/run" --cell 50 -o "$WORK/own.svg" > /dev/null || fail "ais density RUN_DIR as SVG"
python3 - "$WORK" <<'PY' || fail "the page's cells differ from forehand ais density's"
import json, re, sys
work = sys.argv[1]
def page_density(path):
    page = open(path).read()
    return json.loads(re.search(r'<script id="fleet-data" type="application/json">(.*?)</script>', page, re.S).group(1))["density"]
for name, tracks_at_least in (("archive", 10), ("own", 5)):
    d, g = page_density(f"{work}/{name}.html"), json.load(open(f"{work}/{name}.json"))
    for k in ("cell_m", "x0", "y0", "nx", "ny", "occupied_cells"):
        assert d[k] == g[k], (name, k, d[k], g[k])
    assert len(d["seconds"]) == d["nx"] * d["ny"] and d["seconds"] == g["seconds"], f"{name}: cell values differ"
    assert d["tracks"] >= tracks_at_least and g["vessel_seconds"] > 1000 and d["occupied_cells"] > 5, (name, d["tracks"], g["vessel_seconds"])
    print(f"  {name}: {d['nx']} x {d['ny']} cells of {d['cell_m']} m, {d['occupied_cells']} occupied, {g['vessel_seconds']:.0f} vessel-s "
          f"from {d['tracks']} tracks: the page's cells equal forehand ais density's")
# The run's own reports: nelson and the recorded ships it met; over 300 s at most 300 vessel-s each.
own = page_density(f"{work}/own.html")
assert own["source"].startswith("NODE_REPORT") and own["vessel_seconds"] <= 300 * own["tracks"] + 1e-6, own["vessel_seconds"]
PY

# Bad input: a missing traffic file is exit 1 naming it; --cell must be positive.
capture "$FH" replay "$WORK/run" --density "$WORK/none.csv" -o "$WORK/x.html"
want_rc 1 "replay --density with a missing file"
grep -q -- "--density: .*none.csv: cannot open" "$WORK/err" || fail "missing traffic file: $(cat "$WORK/err")"
capture "$FH" replay "$WORK/run" --density --cell 0 -o "$WORK/x.html"
[ "$rc" != 0 ] || fail "--cell 0 accepted"
[ ! -e "$WORK/x.html" ] || fail "a page was written for bad density input"

python3 "$SRC/tests/integration/replay_density.py" "$WORK" "$WORK/archive.html" || fail "density layer in the browser"
echo "replay_density: ok"
