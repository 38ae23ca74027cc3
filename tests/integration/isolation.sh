#!/usr/bin/env bash
# Two missions with different mission ids (and their own LCM ports) run at once on one host,
# sharing the DDS domain: neither ever sees the other's vessels.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
A="$WORK/a.yaml"; B="$WORK/b.yaml"
sed -e 's/^id: two/id: mission-a/' -e 's/start_deployed: false/start_deployed: true/' "$SRC/missions/fleet/two.yaml" > "$A"
sed -e 's/^id: two/id: mission-b/' -e 's/start_deployed: false/start_deployed: true/' -e 's/77\([0-9][0-9]\)/78\1/' \
    -e 's/alder/oak/g' -e 's/birch/pine/g' "$SRC/missions/fleet/two.yaml" > "$B"
"$BIN/forehand" launch "$A" --warp 10 --duration 200 --out "$WORK/ra" -q > /dev/null &
pa=$!
"$BIN/forehand" launch "$B" --warp 10 --duration 200 --out "$WORK/rb" -q > /dev/null &
pb=$!
wait $pa || fail "mission a"; wait $pb || fail "mission b"
ha=$(json "$WORK/ra/summary.json" "sorted(set(k for v in j['vessels'].values() for k in v['reports_heard']))")
hb=$(json "$WORK/rb/summary.json" "sorted(set(k for v in j['vessels'].values() for k in v['reports_heard']))")
[ "$ha" = "['alder', 'birch']" ] || fail "mission a heard $ha"
[ "$hb" = "['oak', 'pine']" ] || fail "mission b heard $hb"
echo "isolation: ok (a heard $ha, b heard $hb)"
