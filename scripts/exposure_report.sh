#!/usr/bin/env bash
# The README's "Exposure and counting semantics" figures: one thesis batch with the exposure
# metrics, both counting semantics and the rate tests and power side by side, dated.
#   scripts/exposure_report.sh [EXPERIMENT] [RUNS_PER_GROUP] [OUT]
# defaults: missions/experiments/batch6.yaml, 10 runs per group, /tmp/forehand-exposure-report.
# Runs the batch (--jobs 2 --drop-logs; a finished OUT is reused, not rerun) and prints Markdown.
set -euo pipefail
cd "$(dirname "$0")/.."
EXP="${1:-missions/experiments/batch6.yaml}"
RUNS="${2:-10}"
OUT="${3:-/tmp/forehand-exposure-report}"
F=build/bin/forehand
[ -x "$F" ] || { echo "exposure_report: build first (scripts/setup.sh)" >&2; exit 1; }
reused=0
[ -f "$OUT/summary.json" ] && reused=1
start=$(date +%s)
"$F" batch "$EXP" --runs "$RUNS" --jobs 2 --drop-logs --out "$OUT" -q > "$OUT.log" 2>&1 || { cat "$OUT.log" >&2; exit 1; }
wall="$(( $(date +%s) - start )) s wall"
[ "$reused" = 1 ] && wall="a finished batch in $OUT reused"
python3 - "$OUT" "$EXP" "$RUNS" "$wall" <<'PY'
import datetime, json, os, sys
out, exp, runs, wall = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
s = json.load(open(os.path.join(out, "summary.json")))
keys = ["encounters", "moos_encounters", "encounters_per_transit", "moos_encounters_per_transit",
        "encounters_per_km", "encounters_per_lane_h", "near_misses", "moos_near_misses",
        "near_misses_per_transit", "lane_transits", "ownship_transits", "distance_km", "lane_time_h"]
by_key = {m["metric"]: m for m in s["metrics"]}
def f(v):
    # small rates (near misses per transit) need significant digits, not two decimals
    return "-" if v is None else ("%.2f" % v if abs(v) >= 1 or v == 0 else "%.3g" % v)
def p(v):
    return "-" if v is None else ("<0.0001" if v < 0.0001 else "%.4f" % v)
print("%s, %s runs per group, --jobs 2, %s; %s on %d cores" % (
    os.path.basename(exp), runs, wall, datetime.date.today().isoformat(), os.cpu_count()))
print()
print("| metric | control | density | change | Welch p | Mann-Whitney p | rate ratio (Poisson p) | power | runs for 80% | flags |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
for k in keys:
    m = by_key[k]
    c, d = m["groups"][0], m["groups"][1]
    rate = "-" if d.get("rate_p") is None else "%s (%s)" % (f(d.get("rate_ratio")), p(d["rate_p"]))
    flags = "; ".join(["control " + x for x in c.get("flags", [])] + ["density " + x for x in d.get("flags", [])]) or "-"
    change = "-" if d["change_pct"] is None else "%+.1f%%" % d["change_pct"]
    power = "-" if d["power"] is None else "%.0f%%" % (100 * d["power"])
    print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
        m["label"], f(c["mean"]), f(d["mean"]), change, p(d["welch_p"]), p(d["mann_whitney_p"]), rate, power,
        d["runs_for_80pct"] if d["runs_for_80pct"] is not None else "-", flags))
PY
