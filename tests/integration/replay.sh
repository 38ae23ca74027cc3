#!/usr/bin/env bash
# forehand replay on a real in-process run (thesis batch 6, density group, 600 s): the page is
# self-contained, headless Chromium renders it, and the screenshot shows every vessel's track in
# its colour (and the logged encounter classes). Also: a run from the process host, a missing
# shoreside log, a damaged vessel log and a directory that is not a run.
source "$(dirname "$0")/lib.sh"
CHROMIUM=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$CHROMIUM" ]; then
  echo "SKIP: chromium is not installed (scripts/setup.sh installs Debian's chromium package)"
  exit 77
fi

"$BIN/forehand" run "$SRC/missions/thesis/batch6_density.yaml" --duration 600 --out "$WORK/run" -q > /dev/null
"$BIN/forehand" replay "$WORK/run" -o "$WORK/replay.html" > "$WORK/replay.out" 2> "$WORK/replay.err" ||
  fail "replay exited $?: $(cat "$WORK/replay.err")"
[ ! -s "$WORK/replay.err" ] || fail "warnings on a complete run: $(cat "$WORK/replay.err")"
echo "  $(cat "$WORK/replay.out")"

# No network: nothing in the page points outside it.
if grep -nEio 'https?://[^" ]*|<(link|img|iframe|object|embed)[ >]|[ "]src=|@import|url\(|fetch\(|XMLHttpRequest' \
     "$WORK/replay.html" > "$WORK/external.txt"; then
  fail "the page references something outside itself: $(head -5 "$WORK/external.txt")"
fi

# What the page carries: every vessel's colour, the encounter classes logged.
python3 - "$WORK/replay.html" > "$WORK/expect.txt" <<'EOF'
import json, re, sys
page = open(sys.argv[1]).read()
data = json.loads(re.search(r'<script id="fleet-data" type="application/json">(.*?)</script>', page, re.S).group(1))
for v in data["vessels"]:
    assert v["samples_read"] > 5000 and len(v["t"]) >= 2, f'{v["name"]}: {v["samples_read"]} poses read, {len(v["t"])} kept'
    print("track", v["name"], v["colour"])
for c in sorted({e["class"] for e in data["encounters"]}):
    print("class", c, data["class_colours"][c])
assert any(p["label"] == "lane" for p in data["polygons"]), "no lane polygon"
EOF
[ "$(grep -c '^track' "$WORK/expect.txt")" = 5 ] || fail "want 5 tracks: $(cat "$WORK/expect.txt")"

# Render in headless Chromium; the page opens at the end of the run with the whole tracks drawn.
chrome() {
  timeout 60 "$CHROMIUM" --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run \
    --user-data-dir="$WORK/chromium" --window-size=1200,900 --virtual-time-budget=3000 "$@" 2> "$WORK/chromium.err"
}
chrome --screenshot="$WORK/shot.png" "file://$WORK/replay.html" > /dev/null ||
  fail "chromium failed: $(tail -5 "$WORK/chromium.err")"
[ -s "$WORK/shot.png" ] || fail "no screenshot: $(tail -5 "$WORK/chromium.err")"
chrome --dump-dom "file://$WORK/replay.html" > "$WORK/dom.html" || fail "chromium --dump-dom failed"
grep -q 'data-ready="1"' "$WORK/dom.html" || fail "the page's script did not finish (no data-ready on body)"
grep -q 'data-tracks="5"' "$WORK/dom.html" || fail "the page did not draw 5 tracks"

# Each track colour must cover far more pixels than its legend swatch and vessel marker (~150 px).
colours=$(awk '{print $3}' "$WORK/expect.txt")
# shellcheck disable=SC2086
python3 "$SRC/tests/integration/png_colours.py" "$WORK/shot.png" $colours > "$WORK/pixels.txt"
while read -r kind name colour; do
  n=$(awk -v c="$colour" '$1 == c {print $2}' "$WORK/pixels.txt")
  want=400
  [ "$kind" = class ] && want=20
  [ "$n" -ge "$want" ] || fail "$kind $name ($colour): $n pixels in the screenshot, want >= $want"
  echo "  $kind $name $colour: $n pixels"
done < "$WORK/expect.txt"

# A run of the process host (real processes, udpm in a private network namespace) replays too.
unshare -rn bash -c 'ip link set lo up && ip route add 224.0.0.0/4 dev lo &&
  "$0/forehand" launch "$1/missions/alpha.yaml" --warp 20 --duration 120 --out "$2/launched" -q' \
  "$BIN" "$SRC" "$WORK" > /dev/null
"$BIN/forehand" replay "$WORK/launched" -o "$WORK/launched.html" -q 2> "$WORK/launched.err" ||
  fail "replay of a launched run failed: $(cat "$WORK/launched.err")"
python3 - "$WORK/launched.html" <<'EOF' || fail "launched run: no usable henry track"
import json, re, sys
page = open(sys.argv[1]).read()
data = json.loads(re.search(r'<script id="fleet-data" type="application/json">(.*?)</script>', page, re.S).group(1))
assert data["host"] == "process", data["host"]
henry = data["vessels"][0]
assert henry["name"] == "henry" and henry["source"] == "NAV" and henry["samples_read"] > 500, (henry["name"], henry["samples_read"])
EOF

# Damage: no shoreside log -> tracks only, with a warning; a garbled vessel log -> a warning
# naming it, its track from the shoreside's reports; not a run directory -> exit 2.
cp -r "$WORK/run" "$WORK/damaged"
rm "$WORK/damaged/logs/shoreside.lcmlog"
"$BIN/forehand" replay "$WORK/damaged" -o "$WORK/noshore.html" -q 2> "$WORK/noshore.err" || fail "no shoreside log: exit $?"
grep -q "shoreside.lcmlog: missing; no encounters shown" "$WORK/noshore.err" || fail "no warning: $(cat "$WORK/noshore.err")"
cp "$WORK/run/logs/shoreside.lcmlog" "$WORK/damaged/logs/"
head -c 20000 /dev/urandom > "$WORK/damaged/logs/abe.lcmlog"
"$BIN/forehand" replay "$WORK/damaged" -o "$WORK/garbled.html" -q 2> "$WORK/garbled.err" || fail "garbled log: exit $?"
grep -q "abe.lcmlog: not an LCM log" "$WORK/garbled.err" || fail "no warning for abe: $(cat "$WORK/garbled.err")"
grep -q "abe: no NAV in logs/abe.lcmlog; track from the shoreside's NODE_REPORTs" "$WORK/garbled.err" ||
  fail "abe not taken from the shoreside: $(cat "$WORK/garbled.err")"
mkdir -p "$WORK/notrun"
set +e
"$BIN/forehand" replay "$WORK/notrun" -o "$WORK/x.html" 2> "$WORK/notrun.err"; rc=$?
set -e
[ "$rc" = 2 ] || fail "not a run directory: exit $rc, want 2"
[ "$(wc -l < "$WORK/notrun.err")" = 1 ] && grep -q "not a run directory" "$WORK/notrun.err" ||
  fail "not a run directory: $(cat "$WORK/notrun.err")"
[ ! -e "$WORK/x.html" ] || fail "wrote a page for a directory that is not a run"
"$BIN/forehand" replay --help | grep "Example:" > /dev/null || fail "replay --help has no example"
echo "replay: ok ($(stat -c %s "$WORK/replay.html") bytes, $(grep -c . "$WORK/expect.txt") colours found in the screenshot)"
