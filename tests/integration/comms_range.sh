#!/usr/bin/env bash
# With comms_range smaller than the field, no vessel ever receives a report of a vessel beyond
# range; within range they do hear each other.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
sed -e 's/comms_range: 300/comms_range: 60/' -e 's/critical_range: 30/critical_range: 10/' \
    -e 's/start_deployed: false/start_deployed: true/' "$SRC/missions/fleet/two.yaml" > "$WORK/two_short.yaml"
"$BIN/forehand" launch "$WORK/two_short.yaml" --warp 10 --duration 200 --out "$WORK/run" -q > /dev/null
S="$WORK/run/summary.json"
for v in alder birch; do
  r=$(json "$S" "j['vessels']['$v']['max_heard_range_m']")
  n=$(json "$S" "sum(j['vessels']['$v']['reports_heard'].values())")
  [ "$n" -gt 0 ] || fail "$v never heard the other vessel (they pass within 60 m)"
  # 60 m plus what two vessels at 2 m/s move between the relay decision and the receipt.
  python3 -c "import sys; sys.exit(0 if $r <= 65 else 1)" || fail "$v heard a report from $r m away (comms_range 60)"
  echo "  $v heard $n reports, farthest at $r m"
done
"$BIN/forehand" run "$WORK/two_short.yaml" --duration 200 --out "$WORK/inproc" -q > /dev/null
r=$(json "$WORK/inproc/summary.json" "max(j['vessels'][v]['max_heard_range_m'] for v in ('alder','birch'))")
python3 -c "import sys; sys.exit(0 if 0 < $r <= 65 else 1)" || fail "in-process: farthest report heard at $r m"
echo "comms_range: ok"
