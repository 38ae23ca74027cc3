#!/usr/bin/env bash
# forehand colregs on a real run of a two-vessel crossing mission (in-process host): the report,
# --json / --csv agreeing with it, --ownship, the alogcd exit codes, bad arguments and damaged input.
source "$(dirname "$0")/lib.sh"
FH="$BIN/forehand"
"$FH" run "$SRC/missions/colregs_crossing.yaml" --out "$WORK/run" -q > /dev/null
RUN="$WORK/run"

col() { capture "$FH" colregs "$@"; }  # -> $WORK/out, $WORK/err, $rc (lib.sh)

# The report: both vessels avoid, so encounters and no collision (exit 0).
col "$RUN"
want_rc 0 "the crossing run"
grep -qF "Evaluating COLREGS encounters in run : $RUN" "$WORK/out" || fail "run not named: $(cat "$WORK/out")"
grep -qE "^  ownship alder: alert_range 60.0 m, safe_cpa 30.0 m, collision_range 5.0 m" "$WORK/out" \
  || fail "alder's parameters not from the mission: $(cat "$WORK/out")"
grep -qE "^Encounters: +[1-9][0-9]*  \(safe [0-9]+, headon" "$WORK/out" || fail "no Encounters line: $(cat "$WORK/out")"
grep -qE "^Collisions: +0$" "$WORK/out" || fail "Collisions line"
[ ! -s "$WORK/err" ] || fail "warnings on an intact run: $(cat "$WORK/err")"

# --json parses and agrees with itself and with --csv.
col "$RUN" --json
want_rc 0 "--json"
python3 - "$WORK/out" <<'PY' || fail "--json: $(head -c 800 "$WORK/out")"
import json, sys
j = json.load(open(sys.argv[1]))
t = j["totals"]
assert t["encounters"] == len(j["encounters"]) > 0, t
assert sum(t["by_situation"].values()) == t["encounters"]
assert t["collisions"] == 0 and j["warnings"] == [] and j["errors"] == []
sits = {"safe", "headon", "overtaking", "overtaken", "crossing_giveway", "crossing_standon"}
for e in j["encounters"]:
    assert e["situation"] in sits and e["role"] in ("none", "giveway", "standon"), e
    assert e["pass"] in ("none", "ahead", "astern")
    assert 0 <= e["scores"]["score"] <= 1 and e["cpa_m"] >= 0
    assert e["manoeuvre"] is None or e["manoeuvre"]["side"] in ("starboard", "port", "speed")
assert {o["vessel"] for o in j["runs"][0]["ownships"]} == {"alder", "birch"}
assert j["runs"][0]["vessels"] == {"alder": "NAV", "birch": "NAV"}
print(t["encounters"])
PY
n=$(json "$WORK/out" 'j["totals"]["encounters"]')
col "$RUN" --csv
[ "$(($(wc -l < "$WORK/out") - 1))" = "$n" ] || fail "--csv: $(wc -l < "$WORK/out") lines for $n encounters"
head -1 "$WORK/out" | grep -q "^run,t_alert,ownship,contact,situation,role," || fail "--csv header"

# --ownship: only its records.
col "$RUN" --ownship alder --json
python3 -c "
import json; j=json.load(open('$WORK/out'))
assert j['encounters'] and all(e['ownship'] == 'alder' for e in j['encounters'])" || fail "--ownship alder"
# An alert range nothing comes within: no encounters, exit 3.
col "$RUN" --alert-range 1
want_rc 3 "no encounters"

# Bad arguments and unreadable input: exit 1 (2 means collisions here), the problem named.
col "$RUN" --alert-range 0
want_rc 1 "--alert-range 0"
grep -qF -- "--alert-range: 0 is out of range; allowed: a number > 0" "$WORK/err" || fail "--alert-range 0: $(cat "$WORK/err")"
col "$RUN" --alert-range lots
want_rc 1 "--alert-range lots"
# The other thresholds: each checked on its own (NaN, negative), and together.
col "$RUN" --safe-cpa nan
want_rc 1 "--safe-cpa nan"
grep -qF -- "--safe-cpa: 'nan' is not a finite number" "$WORK/err" || fail "--safe-cpa nan: $(cat "$WORK/err")"
col "$RUN" --collision-range -1
want_rc 1 "--collision-range -1"
grep -qF -- "--collision-range: -1 is out of range; allowed: a number >= 0" "$WORK/err" || fail "--collision-range -1: $(cat "$WORK/err")"
col "$RUN" --safe-cpa 5 --collision-range 6
want_rc 1 "--collision-range above --safe-cpa"
grep -qF -- "--collision-range 6 must be below --safe-cpa 5" "$WORK/err" || fail "collision above safe: $(cat "$WORK/err")"
col "$RUN" --headon-bearing 100
want_rc 1 "--headon-bearing 100"
col "$RUN" --collision-range 40  # above the mission's safe_cpa (30): the evaluation says why
want_rc 1 "--collision-range 40"
grep -qF "need 0 <= collision_range < safe_cpa" "$WORK/err" || fail "--collision-range 40: $(cat "$WORK/err")"
col "$RUN" --safe-cpa 20 --in-extremis-range 25 --apparent-course 45 --round-turn 200
want_rc 0 "thresholds given"
grep -qE "^  ownship alder: alert_range 60.0 m, safe_cpa 20.0 m, collision_range 5.0 m, in_extremis_range 25.0 m \(.*--safe-cpa, --in-extremis-range, --apparent-course, --round-turn\)" "$WORK/out" \
  || fail "thresholds not applied: $(cat "$WORK/out")"
col "$WORK/no_such_run"
want_rc 1 "missing run"
grep -qF "no_such_run: no such directory" "$WORK/err" || fail "missing run: $(cat "$WORK/err")"
mkdir "$WORK/empty"
col "$WORK/empty"
want_rc 1 "not a run directory"
grep -qF "not a run directory" "$WORK/err" || fail "empty dir: $(cat "$WORK/err")"

# A vessel log cut in the middle: a warning naming the damage, the evaluation of what came before.
cp -r "$RUN" "$WORK/cut"
log="$WORK/cut/logs/alder.lcmlog"
truncate -s $(( $(stat -c %s "$log") / 2 + 7 )) "$log"
col "$WORK/cut"
[ "$rc" = 0 ] || [ "$rc" = 3 ] || fail "a truncated log: exit $rc: $(cat "$WORK/err")"
grep -qE "alder.lcmlog: .* at byte [0-9]+ \(event [0-9]+; last good event at log time [0-9.]+ s\)" "$WORK/err" \
  || fail "truncation warning: $(cat "$WORK/err")"

"$FH" colregs --help | grep -F "forehand colregs runs/crossing" > /dev/null || fail "--help has no example"
echo "colregs: ok ($n encounters)"
