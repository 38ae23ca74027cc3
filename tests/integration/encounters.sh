#!/usr/bin/env bash
# forehand encounters on real runs of thesis batch 6 (both hosts): alogcd's report lines and exit
# codes, --terse / --json / --csv agreeing with each other, recomputation with the run's own
# ranges reproducing the logged tally, and clear errors for bad arguments and unreadable input.
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
MISSION="$SRC/missions/thesis/batch6_density.yaml"
FH="$BIN/forehand"
"$FH" run "$MISSION" --duration 900 --out "$WORK/run" -q > /dev/null
RUN="$WORK/run"

enc() { capture "$FH" encounters "$@"; }  # -> $WORK/out, $WORK/err, $rc (lib.sh)

# The report and its exit code: 2 with collisions, else 0 (the run has encounters).
enc "$RUN"
grep -qE '^Encounters:  [0-9]+  \(avg [0-9]+\.[0-9]{2} m\)$' "$WORK/out" || fail "no Encounters line: $(cat "$WORK/out")"
grep -qE '^Near Misses: [0-9]+  \(avg [0-9]+\.[0-9]{2} m\)$' "$WORK/out" || fail "no Near Misses line"
grep -qE '^Collisions:  [0-9]+  \(avg [0-9]+\.[0-9]{2} m\)$' "$WORK/out" || fail "no Collisions line"
grep -qF "Analyzing collision encounters in file : $RUN/logs/shoreside.lcmlog" "$WORK/out" || fail "log not named"
report_rc=$rc
cp "$WORK/out" "$WORK/report"
enc "$RUN" --terse
[ "$rc" = "$report_rc" ] || fail "--terse exit $rc, report exit $report_rc"
terse=$(cat "$WORK/out")
[[ "$terse" =~ ^([0-9]+)/([0-9]+)/([0-9]+)$ ]] || fail "--terse: '$terse'"
n=${BASH_REMATCH[1]}; coll=${BASH_REMATCH[3]}
[ "$n" -gt 0 ] || fail "the run has no encounters to test with"
if [ "$coll" -gt 0 ]; then want_rc 2 "collisions"; else want_rc 0 "no collisions"; fi
if grep -q "^Collision Worst: " "$WORK/report"; then worst=yes; else worst=no; fi
[ "$worst" = "$([ "$coll" -gt 0 ] && echo yes || echo no)" ] || fail "Collision Worst line with $coll collisions"

# --json: the ARCHITECTURE.md fields, the same figures as --terse and as summary.json.
enc "$RUN" --json
python3 - "$WORK/out" "$RUN/summary.json" "$terse" <<'PY' || fail "--json does not match: $(head -c 600 "$WORK/out")"
import json, sys
j = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))["encounters"]
for k in ["encounters", "encounter_avg_m", "near_misses", "near_miss_avg_m", "collisions", "collision_avg_m",
          "collision_worst_m", "events", "warnings"]:
    assert k in j, k
assert "%d/%d/%d" % (j["encounters"], j["near_misses"], j["collisions"]) == sys.argv[3]
assert len(j["events"]) == j["encounters"]
for e in j["events"]:
    assert set(["t", "a", "b", "cpa_m", "class", "x", "y"]) <= set(e), e
    assert e["cpa_m"] <= 70 and e["class"] in ("encounter", "near_miss", "collision")
assert j["warnings"] == []
for k in ["encounters", "near_misses", "collisions", "encounter_avg_m"]:
    assert j[k] == s[k], k
PY
# --csv: a header and one row per event.
enc "$RUN" --csv
[ "$(head -1 "$WORK/out")" = "t,a,b,cpa_m,class,x,y,log" ] || fail "--csv header: $(head -1 "$WORK/out")"
[ "$(($(wc -l < "$WORK/out") - 1))" = "$n" ] || fail "--csv rows: $(wc -l < "$WORK/out") lines for $n events"

# Recomputed with the run's own ranges (70 / 15 / 5): the logged tally, event for event.
enc "$RUN" --encounter-range 70 --near-miss-range 15 --collision-range 5 --json
"$FH" encounters "$RUN" --json > "$WORK/logged.json" || true
python3 - "$WORK/out" "$WORK/logged.json" <<'PY' || fail "recomputed events differ from the logged ones"
import json, sys
key = lambda e: (e["t"], e["a"], e["b"], e["cpa_m"], e["class"], e["x"], e["y"])
re, lo = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert [key(e) for e in re["events"]] == [key(e) for e in lo["events"]], (len(re["events"]), len(lo["events"]))
PY
# All passes counted as collisions -> exit 2; none inside the range -> exit 3.
enc "$RUN" --encounter-range 70 --near-miss-range 70 --collision-range 70 --terse
want_rc 2 "every event a collision"
[ "$(cat "$WORK/out")" = "$n/$n/$n" ] || fail "70/70/70: $(cat "$WORK/out"), want $n/$n/$n"
enc "$RUN" --encounter-range 0 --near-miss-range 0 --collision-range 0 --terse
want_rc 3 "no encounters"
[ "$(cat "$WORK/out")" = "0/0/0" ] || fail "0/0/0: $(cat "$WORK/out")"
# --ownship: only that vessel's pairs.
enc "$RUN" --ownship abe --json
python3 -c "
import json,sys; j=json.load(open('$WORK/out'))
assert all('abe' in (e['a'], e['b']) for e in j['events'])" || fail "--ownship abe kept other pairs"

# Bad arguments: exit 1 (2 means collisions here) and a message naming what is wrong.
enc "$RUN" --encounter-range 50
want_rc 1 "partial ranges"
grep -qF "missing --near-miss-range, --collision-range" "$WORK/err" || fail "partial ranges: $(cat "$WORK/err")"
enc "$RUN" --encounter-range 10 --near-miss-range 20 --collision-range 5
want_rc 1 "ranges out of order"
grep -qF "ranges out of order" "$WORK/err" || fail "out of order: $(cat "$WORK/err")"
enc "$RUN" --no-such-option
want_rc 1 "unknown option"
# Unreadable input: exit 1 naming the file.
head -c 3000 /dev/urandom > "$WORK/garbage.lcmlog"
enc "$WORK/garbage.lcmlog"
want_rc 1 "garbage file"
grep -qF "garbage.lcmlog: not an LCM log" "$WORK/err" || fail "garbage: $(cat "$WORK/err")"
enc "$WORK/no_such_run"
want_rc 1 "missing run"
grep -qF "no_such_run" "$WORK/err" || fail "missing run not named"
# A log cut in the middle: a warning with the byte offset, and the tally of what came before.
cp "$RUN/logs/shoreside.lcmlog" "$WORK/cut.lcmlog"
truncate -s $(( $(stat -c %s "$WORK/cut.lcmlog") / 2 + 7 )) "$WORK/cut.lcmlog"
enc "$WORK/cut.lcmlog" --terse
[ "$rc" != 1 ] || fail "a truncated log is unreadable: $(cat "$WORK/err")"
grep -qE "cut.lcmlog: .* at byte [0-9]+ \(event [0-9]+; last good event at log time [0-9.]+ s\)" "$WORK/err" \
  || fail "truncation warning: $(cat "$WORK/err")"

# The process host: a short live run at warp 20 is read the same way.
"$FH" launch "$MISSION" --warp 20 --duration 300 --out "$WORK/live" -q > /dev/null
enc "$WORK/live" --terse
[[ "$rc" = 0 || "$rc" = 2 || "$rc" = 3 ]] || fail "process-host run: exit $rc: $(cat "$WORK/err")"
[[ "$(cat "$WORK/out")" =~ ^[0-9]+/[0-9]+/[0-9]+$ ]] || fail "process-host run: $(cat "$WORK/out")"
live_logged=$(cat "$WORK/out")
enc "$WORK/live" --terse --encounter-range 70 --near-miss-range 15 --collision-range 5
live_re=$(cat "$WORK/out")
echo "encounters: ok (in-process $terse; process host logged $live_logged, recomputed $live_re)"
