#!/usr/bin/env bash
# shoreside.collisions.semantics: moos on both hosts: missions/fleet/two.yaml (two kayaks crossing at
# the centre every 150 s, from 75 s on), deployed from the start, 500 s run in-process and launched (real processes,
# udpm, in a network namespace of its own). Both hosts' live detectors count as uFldCollisionDetect
# and agree pass for pass; the in-process events are exactly the recomputation from the logs; and
# they are not Forehand's cpa count (MOOS never counts a pair's first pass).
source "$(dirname "$0")/lib.sh"
in_own_netns "$@"
export FOREHAND_STATE_DIR="$WORK/state"
FH="$BIN/forehand"
sed -e 's/start_deployed: false/start_deployed: true/' -e 's/collisions: {encounter_range/collisions: {semantics: moos, encounter_range/' \
  "$SRC/missions/fleet/two.yaml" > "$WORK/two_moos.yaml"
grep -q "semantics: moos" "$WORK/two_moos.yaml" || fail "could not set semantics: moos"
"$FH" run "$WORK/two_moos.yaml" --duration 500 --out "$WORK/inproc" -q > /dev/null || fail "forehand run"
"$FH" launch "$WORK/two_moos.yaml" --warp 25 --duration 500 --out "$WORK/launched" -q > "$WORK/launch.txt" 2>&1 || fail "launch: $(cat "$WORK/launch.txt")"
"$FH" encounters "$WORK/inproc" --encounter-range 50 --near-miss-range 10 --collision-range 5 --json > "$WORK/cpa.json" || [ $? = 2 ] ||
  fail "forehand encounters (cpa recomputation)"
python3 - "$WORK/inproc/summary.json" "$WORK/launched/summary.json" "$WORK/cpa.json" <<'PY' || fail "MOOS semantics on both hosts"
import json, sys
i, l, cpa = (json.load(open(p)) for p in sys.argv[1:4])
key = lambda e: (e["a"], e["b"], e["class"])
for name, s in (("inproc", i), ("launched", l)):
    assert s["encounters_semantics"] == "moos", (name, s.get("encounters_semantics"))
    assert s["encounters"]["encounters"] >= 2, (name, s["encounters"])
# In-process the live rounds are the recomputation's: the same events, to the microsecond.
assert i["encounters"] == i["encounters_moos"], (i["encounters"]["events"], i["encounters_moos"]["events"])
# Launched, reports meet rounds as the wall clock has them: the same passes.
assert [key(e) for e in l["encounters"]["events"]] == [key(e) for e in l["encounters_moos"]["events"]], l
# Both hosts: pass for pass, the sampled CPA within 3 m (2 m/s each: 0.5 s between reports) and
# the passes as far apart (a loaded machine may start the launched vessels some seconds late; the
# 500 s leave room for that before the third crossing at 525 s).
ie, le = i["encounters"]["events"], l["encounters"]["events"]
assert [key(e) for e in ie] == [key(e) for e in le], ([key(e) for e in ie], [key(e) for e in le])
for a, b in zip(ie, le):
    assert abs(a["cpa_m"] - b["cpa_m"]) <= 3, (a, b)
for k in range(1, len(ie)):
    assert abs((ie[k]["t"] - ie[k - 1]["t"]) - (le[k]["t"] - le[k - 1]["t"])) <= 3, (ie, le)
# Forehand's count of the same run has the first pass too.
assert cpa["encounters"] == len(ie) + 1, (cpa["encounters"], len(ie))
print("  moos semantics: in-process %s, launched %s; cpa recomputed: %d events" % (
    [(round(e["t"], 2), e["class"], round(e["cpa_m"], 2)) for e in ie], [(round(e["t"], 2), e["class"], round(e["cpa_m"], 2)) for e in le],
    cpa["encounters"]))
PY
"$FH" log grep "$WORK/launched/logs/shoreside.lcmlog" ENCOUNTER_TOTAL > "$WORK/appcast.txt" 2>&1 || true
grep -q "NEAR_MISS_TOTAL = .*COLLISION_TOTAL = " "$WORK/appcast.txt" || fail "the collisions appcast has no MOOS totals: $(head -c 300 "$WORK/appcast.txt")"
echo "collisions_moos: ok"
