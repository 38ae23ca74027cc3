#!/usr/bin/env python3
"""Markdown tables from finished `forehand batch --out` folders (their summary.json).

  scripts/batch_report.py table OUT [--header TEXT]      the exposure / semantics rows of one batch
  scripts/batch_report.py reproduction DIR --timing FILE the report of DIR/batch1 .. DIR/batch6

Used by scripts/exposure_report.sh and scripts/reproduction_report.sh; every row is one comparison
(a group against the control): means, change, Welch, Mann-Whitney, the exact Poisson rate test, the
Welch test's power at the observed difference, the runs per group for 80 % power and the flags.
"""
import argparse
import datetime
import json
import os
import sys

EXPOSURE_ROWS = ["encounters", "moos_encounters", "encounters_per_transit", "moos_encounters_per_transit",
                 "encounters_per_km", "encounters_per_lane_h", "near_misses", "moos_near_misses",
                 "near_misses_per_transit", "lane_transits", "ownship_transits", "distance_km", "lane_time_h"]
REPRODUCTION_ROWS = ["encounters", "encounters_per_transit", "moos_encounters", "moos_encounters_per_transit",
                     "encounter_cpa_mean_m", "moos_encounter_cpa_mean_m", "near_misses", "moos_near_misses",
                     "collisions", "moos_collisions", "lane_transits", "ownship_mean_speed_mps", "lane_time_h"]


def num(v):
    # small rates (near misses per transit) need significant digits, not two decimals
    return "-" if v is None else ("%.2f" % v if abs(v) >= 1 or v == 0 else "%.3g" % v)


def pval(v):
    return "-" if v is None else ("<0.0001" if v < 0.0001 else "%.4f" % v)


def load(out):
    path = os.path.join(out, "summary.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.exit("batch_report: %s: %s" % (path, e))


def table(summary, keys):
    by_key = {m["metric"]: m for m in summary["metrics"]}
    control = summary["control"]
    lines = ["| metric | group | control | group mean | change | Welch p | Mann-Whitney p | rate ratio (Poisson p) | power | runs for 80% | flags |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for k in keys:
        m = by_key.get(k)
        if m is None:
            continue
        c = next(g for g in m["groups"] if g["group"] == control)
        for d in (g for g in m["groups"] if g["group"] != control):
            rate = "-" if d.get("rate_p") is None else "%s (%s)" % (num(d.get("rate_ratio")), pval(d["rate_p"]))
            flags = "; ".join(["control " + x for x in c.get("flags", [])] + [d["group"] + " " + x for x in d.get("flags", [])])
            change = "-" if d["change_pct"] is None else "%+.1f%%" % d["change_pct"]
            power = "-" if d.get("power") is None else "%.0f%%" % (100 * d["power"])
            runs = "-" if d.get("runs_for_80pct") is None else str(d["runs_for_80pct"])
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                m["label"], d["group"], num(c["mean"]), num(d["mean"]), change, pval(d["welch_p"]),
                pval(d["mann_whitney_p"]), rate, power, runs, flags or "-"))
    return "\n".join(lines)


def reproduction(folder, timing):
    times = {}
    if timing and os.path.exists(timing):
        for line in open(timing):
            name, runs, wall = line.split()
            times[name] = (runs, wall)
    total = sum(int(w) for _, w in times.values())
    print("# Forehand: the six thesis batches reproduced\n")
    print("%s on %d cores; %s s wall for all six (`scripts/reproduction_report.sh`). Each section: the\n"
          "comparisons of every group with the control, per run and per lane transit, counted by Forehand (true\n"
          "CPA between reports) and as MOOS's uFldCollisionDetect would (sampled ranges), with the exact Poisson\n"
          "rate test, the power of the Welch test at the observed difference and the runs per group for 80 %%.\n"
          % (datetime.date.today().isoformat(), os.cpu_count(), total))
    for n in range(1, 7):
        name = "batch%d" % n
        out = os.path.join(folder, name)
        if not os.path.exists(os.path.join(out, "summary.json")):
            print("## Batch %d\n\nnot run\n" % n)
            continue
        s = load(out)
        runs, wall = times.get(name, ("?", "?"))
        print("## Batch %d\n" % n)
        sizes = " + ".join("%d %s" % (g["n"], g["group"]) for g in s["metrics"][0]["groups"])
        size = ("every run (%s)" if runs == "all" else "at most %s runs per group (%%s)" % runs) % sizes
        print("%s, %s s wall.\n" % (size[0].upper() + size[1:], wall))
        print(table(s, REPRODUCTION_ROWS))
        print()
        for svg in ("encounters.svg", "encounters_per_transit.svg", "encounters_moos.svg", "encounter_cpa.svg"):
            print("![%s %s](%s/%s)" % (name, svg[:-4], name, svg))
        print()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("table")
    t.add_argument("out")
    t.add_argument("--header", default="")
    r = sub.add_parser("reproduction")
    r.add_argument("folder")
    r.add_argument("--timing", default="")
    a = ap.parse_args()
    if a.cmd == "table":
        if a.header:
            print(a.header + "\n")
        print(table(load(a.out), EXPOSURE_ROWS))
    else:
        reproduction(a.folder, a.timing)


if __name__ == "__main__":
    main()
