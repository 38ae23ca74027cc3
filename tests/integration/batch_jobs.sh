#!/usr/bin/env bash
# forehand batch: --jobs 1 and --jobs 2 give identical rows and identical logs; every output is written.
source "$(dirname "$0")/lib.sh"
EXP="$SRC/tests/integration/fixtures/batch_small.yaml"
"$BIN/forehand" batch "$EXP" --jobs 1 --out "$WORK/j1" -q > "$WORK/j1.txt" || fail "batch --jobs 1 failed: $(cat "$WORK/j1.txt")"
"$BIN/forehand" batch "$EXP" --jobs 2 --out "$WORK/j2" -q > "$WORK/j2.txt" || fail "batch --jobs 2 failed: $(cat "$WORK/j2.txt")"
cmp "$WORK/j1/runs.csv" "$WORK/j2/runs.csv" || fail "runs.csv differs between --jobs 1 and --jobs 2"
cmp "$WORK/j1/runs.json" "$WORK/j2/runs.json" || fail "runs.json differs between --jobs 1 and --jobs 2"
for d in "$WORK"/j1/runs/*/; do
  run=$(basename "$d")
  for f in "$d"logs/*.lcmlog; do
    cmp "$f" "$WORK/j2/runs/$run/logs/$(basename "$f")" || fail "$run/$(basename "$f") differs between --jobs 1 and 2"
  done
done
[ "$(wc -l < "$WORK/j1/runs.csv")" = 5 ] || fail "runs.csv should hold a header and 4 rows: $(cat "$WORK/j1/runs.csv")"
head -1 "$WORK/j1/runs.csv" | grep -q '^group,index,seed,nelson_speed,nelson_heading,abe_speed,deb_start_y,encounters,' ||
  fail "runs.csv header: $(head -1 "$WORK/j1/runs.csv")"
for f in summary.md summary.json encounters.svg encounter_cpa.svg encounters_per_transit.svg encounters_moos.svg experiment.yaml; do
  [ -s "$WORK/j1/$f" ] || fail "$f missing"
done
grep -q '^| encounters | control |' "$WORK/j1/summary.md" || fail "summary.md has no encounters row: $(cat "$WORK/j1/summary.md")"
grep -q '<svg' "$WORK/j1/encounters.svg" || fail "encounters.svg is not SVG"
grep -q 'Throughput: 4 runs' "$WORK/j2.txt" || fail "no throughput line: $(cat "$WORK/j2.txt")"
# Each row holds the draws that its mission was run with, and the paired runs share them.
python3 - "$WORK/j1" <<'PY' || fail "rows do not match their missions"
import json, sys, yaml
out = sys.argv[1]
rows = json.load(open(out + "/runs.json"))
assert len(rows) == 4, rows
by = {(r["group"], r["index"]): r for r in rows}
for i in (0, 1):
    assert by[("control", i)]["draws"] == by[("density", i)]["draws"], i
    assert by[("control", i)]["seed"] == by[("density", i)]["seed"], i
for r in rows:
    m = yaml.safe_load(open(f'{out}/runs/{r["group"]}-{r["index"]}/mission.yaml'))
    nelson = m["vessels"][0]
    assert nelson["helm"]["behaviors"][0]["speed"] == r["draws"]["nelson_speed"], r
    assert nelson["start"]["heading"] == r["draws"]["nelson_heading"], r
    assert m["seed"] == r["seed"] and m["duration"] == 300, m
    names = [b["name"] for b in nelson["helm"]["behaviors"]]
    assert ("density_count" in names) == (r["group"] == "density"), names
    for k in ("encounters", "near_misses", "collisions", "ownship_transits", "ownship_mean_speed_mps", "time_per_crossing_s"):
        assert k in r["metrics"], k
    # Exposure (the lane is the density_count polygon of the base mission, in both groups) and
    # the MOOS counting, which never counts more passes than the true-CPA counting here.
    m = r["metrics"]
    assert m["lane_time_h"] is not None and m["lane_time_h"] >= 0 and m["distance_km"] > 0, m
    assert m["moos_encounters"] <= m["encounters"], m
    if m["lane_transits"]:
        assert abs(m["encounters_per_transit"] - m["encounters"] / m["lane_transits"]) < 1e-12, m
    assert abs(m["encounters_per_km"] - m["encounters"] / m["distance_km"]) < 1e-12, m
PY
echo "batch_jobs: ok ($(wc -l < "$WORK/j1/runs.csv") lines identical with --jobs 1 and 2)"
