#!/usr/bin/env python3
"""Prints two finished batches of one experiment side by side, as a Markdown table: per group and
metric the mean (and n) in BEFORE and in AFTER, and the paired change where both ran the same runs
(common random numbers: run i of a group has the same draws in both, so the per-run difference
isolates what changed between the two builds).

  scripts/compare_batches.py BEFORE_DIR AFTER_DIR [--label-before X --label-after Y]

Each DIR is a `forehand batch --out` folder (its runs.json). Only runs present in both are paired.
"""
import argparse
import json
import math
import sys
from pathlib import Path

METRICS = [
    ("encounters", "encounters"),
    ("encounter_cpa_mean_m", "mean encounter CPA (m)"),
    ("near_misses", "near misses"),
    ("collisions", "collisions"),
    ("ownship_transits", "ownship transits"),
    ("ownship_mean_speed_mps", "ownship mean speed (m/s)"),
    ("time_per_crossing_s", "time per crossing (s)"),
]


def load(folder):
    path = Path(folder) / "runs.json"
    try:
        rows = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        sys.exit(f"compare_batches: {path}: {e}")
    return {(r["group"], r["index"]): r["metrics"] for r in rows}


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def sd(xs):
    if len(xs) < 2:
        return float("nan")
    m = mean(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def fmt(x):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--label-before", default="before")
    ap.add_argument("--label-after", default="after")
    a = ap.parse_args()
    before, after = load(a.before), load(a.after)
    keys = sorted(set(before) & set(after))
    if not keys:
        sys.exit("compare_batches: the two batches have no run in common")
    groups = sorted({g for g, _ in keys})
    print(f"| metric | group | n | {a.label_before} | {a.label_after} | paired difference (mean +- 95% CI) |")
    print("|---|---|---:|---:|---:|---:|")
    for key, title in METRICS:
        for gi, g in enumerate(groups):
            pairs = [(before[k].get(key), after[k].get(key)) for k in keys if k[0] == g]
            pairs = [(b, c) for b, c in pairs if b is not None and c is not None]
            bs, cs = [b for b, _ in pairs], [c for _, c in pairs]
            diffs = [c - b for b, c in pairs]
            half = 1.96 * sd(diffs) / math.sqrt(len(diffs)) if len(diffs) > 1 else float("nan")
            change = f"{mean(diffs):+.2f} +- {half:.2f}" if diffs and not math.isnan(half) else "-"
            print(f"| {title if gi == 0 else ''} | {g} | {len(pairs)} | {fmt(mean(bs))} | {fmt(mean(cs))} | {change} |")


if __name__ == "__main__":
    main()
