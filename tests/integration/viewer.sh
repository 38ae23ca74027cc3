#!/usr/bin/env bash
# The live viewer against the five-vessel launch (its shoreside.viewer block), in a network
# namespace of its own, driven in headless Chromium over the DevTools Protocol:
#  - the page shows five vessels that move between two screenshots; ALLSTOP for abe shows its
#    acknowledgement and abe stops while the others go on (tests/integration/viewer_page.py);
#  - bad HTTP requests and WebSocket frames are refused with reasons and counted
#    (viewer_protocol.py);
#  - killing the viewer disturbs nothing; restarted with its launch.json command line, a page gets
#    the current state at once, trails from before the restart included;
#  - forehand view RUN_DIR serves the finished run; opened at #t=60 the page shows every vessel
#    where its log has it.
source "$(dirname "$0")/lib.sh"
command -v chromium > /dev/null || { echo "SKIP: chromium is not installed (scripts/setup.sh installs it)"; exit 77; }
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
M="$SRC/missions/fleet/five.yaml"
"$BIN/forehand" launch "$M" --warp 10 --duration 3000 --out "$WORK/run" > "$WORK/launch.txt" 2>&1 &
launcher=$!
"$BIN/forehand" deploy --vessel all "$M" --timeout 10 > "$WORK/deploy.txt" || fail "deploy: $(cat "$WORK/deploy.txt")"
wait_until 10 "the launch prints the viewer's address" grep -q "viewer at http://127.0.0.1:" "$WORK/launch.txt"
address=$(sed -n 's/^forehand launch: viewer at //p' "$WORK/launch.txt")
token=$(json "$WORK/run/launch.json" 'j["viewer"]["token"]')
[ "$address" = "$(json "$WORK/run/viewer.json" 'j["address"]')" ] || fail "launch printed $address, viewer.json says otherwise"
case "$address" in *"?token=$token") ;; *) fail "the printed address $address does not carry the launch's token";; esac
echo "  viewer at $address"

# Nothing in the served page points outside its own server.
python3 -c 'import sys, urllib.request; sys.stdout.write(urllib.request.urlopen(sys.argv[1]).read().decode())' "$address" > "$WORK/page.html"
if grep -nEio 'https?://[^" ]*|<(link|img|iframe|object|embed)[ >]|[ "]src=|@import|url\(|fetch\(|XMLHttpRequest' \
     "$WORK/page.html" > "$WORK/external.txt"; then
  fail "the live page references something outside itself: $(head -5 "$WORK/external.txt")"
fi
abe_sim=$(json "$WORK/run/launch.json" '[p["pid"] for p in j["processes"] if p["group"] == "abe" and p["app"] == "sim"][0]')
python3 "$SRC/tests/integration/viewer_page.py" live "$WORK" "$address" "$abe_sim" || fail "live page"
# forehand view against this launch finds its viewer.
capture "$BIN/forehand" view "$M"
want_rc 0 "forehand view MISSION"
grep -q "has its viewer at $address" "$WORK/out" || fail "forehand view MISSION: $(cat "$WORK/out")"
python3 "$SRC/tests/integration/viewer_protocol.py" "$address" "$token" || fail "protocol"

# The viewer dies: the mission goes on (its node reports keep coming), and a viewer restarted
# by hand with its launch.json command line shows the current state at once.
viewer_pid=$(json "$WORK/run/launch.json" '[p["pid"] for p in j["processes"] if p["app"] == "viewer"][0]')
mapfile -t argv < <(json "$WORK/run/launch.json" '"\n".join([p for p in j["processes"] if p["app"] == "viewer"][0]["argv"])')
kill -KILL "$viewer_pid"
killed_at=$(date +%s.%N)
reports_before=$("$BIN/forehand" log info "$WORK/run/logs/shoreside.lcmlog" 2> /dev/null | awk '$1 == "NODE_REPORT" {print $3}')
sleep 3
reports_after=$("$BIN/forehand" log info "$WORK/run/logs/shoreside.lcmlog" 2> /dev/null | awk '$1 == "NODE_REPORT" {print $3}')
[ "${reports_after:-0}" -gt "${reports_before:-0}" ] || fail "node reports stopped with the viewer ($reports_before -> $reports_after)"
rm -f "$WORK/run/viewer.json"
"${argv[@]}" > "$WORK/viewer2.txt" 2>&1 &
viewer2=$!
wait_until 10 "the restarted viewer serves" test -s "$WORK/run/viewer.json"
python3 - "$(json "$WORK/run/viewer.json" 'j["url"]')" "$killed_at" "$(json "$WORK/run/launch.json" 'j["wall0"]')" \
  "$(json "$WORK/run/launch.json" 'j["warp"]')" <<'EOF' || fail "restarted viewer"
import os, sys, time
sys.path.insert(0, os.environ["FOREHAND_SRC"] + "/tests/integration")
from webclient import WebSocket
url, killed, wall0, warp = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
t0 = time.time()
snap = WebSocket(url.replace("http://", "ws://").rstrip("/") + "/ws").recv_json()
waited = time.time() - t0
mission_now = (time.time() - wall0) * warp
killed_mission = (killed - wall0) * warp
assert snap["type"] == "snapshot" and len(snap["vessels"]) == 5, snap.get("type")
for v in snap["vessels"]:
    assert v["t"], f'{v["name"]}: no trail'
    assert v["t"][0] < killed_mission - 20, f'{v["name"]}: trail starts at {v["t"][0]}, the old viewer was killed at {killed_mission:.0f}'
    if v["name"] != "abe":  # abe's sim was killed by the live page's test: its last report is old
        assert v["last_t"] > mission_now - 5, f'{v["name"]}: last report {v["last_t"]}, mission time now {mission_now:.0f}'
assert len(snap["visuals"]) >= 5, f"only {len(snap['visuals'])} helm shapes after the restart (each vessel has its route)"
print(f"  restarted viewer: snapshot in {waited:.2f} s, trails from t={min(v['t'][0] for v in snap['vessels']):.0f} s "
      f"(killed at {killed_mission:.0f} s), {len(snap['visuals'])} shapes, {len(snap['encounters'])} encounters")
EOF
kill -TERM "$viewer2"; wait "$viewer2" || true

"$BIN/forehand" stop "$M" > /dev/null || true
wait "$launcher" || true

# The finished run, served by forehand view: at t=60 every vessel where its log has it.
: > "$WORK/at60.csv"
for v in nelson abe ben cal deb; do
  "$BIN/forehand" log csv "$WORK/run/logs/$v.lcmlog" NAV --fields x,y > "$WORK/nav_$v.csv" 2> /dev/null
  python3 - "$WORK/nav_$v.csv" "$v" >> "$WORK/at60.csv" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head, rows = rows[0], rows[1:]
best = min(rows, key=lambda r: abs(float(r[0]) - 60.0))
print(f"{sys.argv[2]},{best[1]},{best[2]}")
EOF
done
"$BIN/forehand" view "$WORK/run" --port 0 > "$WORK/view.txt" 2>&1 &
view=$!
wait_until 20 "forehand view serves the run" grep -q " at http://" "$WORK/view.txt"
url=$(sed -n 's/.* at \(http[^ ]*\) .*/\1/p' "$WORK/view.txt")
python3 "$SRC/tests/integration/viewer_page.py" replay "$WORK" "$url" 60 "$WORK/at60.csv" || fail "replay page"
kill -INT "$view"; wait "$view" || fail "forehand view did not end cleanly on Ctrl-C"
echo "viewer: ok"
