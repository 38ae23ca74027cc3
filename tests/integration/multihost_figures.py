"""The link-cut figures of tests/integration/multihost.sh, from the logs of one run per host.

usage: multihost_figures.py WORK WALL0 WARP CUT_AT RESTORED_AT DURATION

WORK/<host>/logs/<host>.lcmlog are the LCM logs; WORK/<host>.reports.csv the node reports of each
(`forehand log csv`: NODE_REPORT on the shoreside, NODE_REPORT_LOCAL on a vessel); WORK/appcast.csv
the shoreside's APPCAST. Each node report carries its vessel's counter (index), so a report that
a vessel's own log holds and the shoreside's does not is a lost message. Times are mission seconds;
the receive time of a message is its log event's wall-clock timestamp on the common epoch.
Prints the figures and exits 1 when a log lost data or the cut was not seen as it should be.
"""
import csv
import statistics
import struct
import sys

work, wall0, warp, cut_at, restored_at, duration = sys.argv[1], *map(float, sys.argv[2:7])
vessels = ["alder", "birch", "cedar"]
problems = []


def events(path, channel):
    """Receive times (mission s) of every event on `channel` of an LCM log, in log order."""
    out = []
    with open(path, "rb") as f:
        data = f.read()
    i = 0
    while i + 28 <= len(data):
        sync, _, ts, clen, dlen = struct.unpack_from(">IqqII", data, i)
        if sync != 0xEDA1DA01:
            problems.append(f"{path}: bad sync at byte {i}")
            break
        ch = data[i + 28:i + 28 + clen].decode()
        if ch == channel:
            out.append((ts / 1e6 - wall0) * warp)
        i += 28 + clen + dlen
    return out


def rows(path):
    return list(csv.DictReader(open(path)))


def mission_t(row):
    return int(row["utime"]) / 1e6


shore = rows(f"{work}/shoreside.reports.csv")
shore_rx = events(f"{work}/shoreside/logs/shoreside.lcmlog", "NODE_REPORT")
if len(shore) != len(shore_rx):
    problems.append(f"shoreside log: {len(shore)} decoded NODE_REPORT rows but {len(shore_rx)} events")
for r, rx in zip(shore, shore_rx):
    r["rx"] = rx
last_shore = max(rx for rx in shore_rx) if shore_rx else 0

print(f"one epoch on every host: wall0 {wall0:.6f}, warp {warp:g}; cut at mission time {cut_at:.1f} s, restored at {restored_at:.1f} s")
for v in vessels:
    own = rows(f"{work}/{v}.reports.csv")
    own_rx = events(f"{work}/{v}/logs/{v}.lcmlog", "NODE_REPORT_LOCAL")
    # No log loses data: the vessel's own log holds every report it made, counter without a gap.
    idx = [int(r["index"]) for r in own]
    gaps = [(a, b) for a, b in zip(idx, idx[1:]) if b != a + 1]
    if gaps:
        problems.append(f"{v}'s own log skips node reports {gaps[:5]}")
    times = [mission_t(r) for r in own]
    max_gap_own = max((b - a for a, b in zip(times, times[1:])), default=0)
    got = [r for r in shore if r["name"] == v]
    got_idx = {int(r["index"]) for r in got}
    # Reports made from the first that reached the shoreside (DDS discovery done) until the
    # shoreside's logger stopped (a margin for the loggers' stop).
    first_got = min((mission_t(r) for r in got), default=float("inf"))
    window = [r for r in own if first_got <= mission_t(r) <= last_shore - 2]
    in_cut = [r for r in window if cut_at <= mission_t(r) <= restored_at]
    outside = [r for r in window if not cut_at <= mission_t(r) <= restored_at]
    lost_cut = sum(int(r["index"]) not in got_idx for r in in_cut)
    lost_out = sum(int(r["index"]) not in got_idx for r in outside)
    # Skew and latency: receive time on the shoreside host minus the report's own mission time.
    lag = [r["rx"] - mission_t(r) for r in got if not cut_at <= mission_t(r) <= restored_at + 5]
    med = statistics.median(lag) if lag else float("nan")
    line = (f"{v}: {len(window)} reports made from {first_got:.1f} s, {len(window) - lost_cut - lost_out} reached the shoreside; lost {lost_cut} of "
            f"{len(in_cut)} during the cut, {lost_out} of {len(outside)} outside it; own log whole (max gap {max_gap_own:.2f} s); "
            f"mission-time lag at the shoreside median {med / warp * 1000:.1f} ms wall ({med:.3f} mission s)")
    print(line)
    if lost_out > max(1, len(outside) // 100):
        problems.append(f"{v} lost {lost_out} reports outside the cut")
    if v != "cedar":
        # The others carry on: the shoreside hears them through the cut without a pause.
        rx = sorted(r["rx"] for r in got if cut_at - 5 <= r["rx"] <= restored_at + 5)
        pause = max((b - a for a, b in zip(rx, rx[1:])), default=99)
        print(f"  {v} during the cut: largest pause at the shoreside {pause:.2f} mission s")
        if pause > 3:
            problems.append(f"the shoreside did not hear {v} for {pause:.1f} s around the cut")
        if lost_cut > max(1, len(in_cut) // 100):
            problems.append(f"{v} lost {lost_cut} reports during cedar's cut")
    else:
        if lost_cut == 0:
            problems.append("cedar lost no report during its cut: the link was not cut")
        late = sum(1 for r in got if cut_at <= mission_t(r) <= restored_at and r["rx"] > restored_at)
        print(f"  {len(in_cut) - lost_cut} of cedar's reports made during the cut reached the shoreside, {late} of them after the "
              f"restore (queued on cedar while its link was down)")
        after = sorted(r["rx"] for r in got if mission_t(r) >= restored_at)
        if not after:
            problems.append("cedar's reports never came back")
        else:
            print(f"  rejoin delay: first report made after the restore at the shoreside {after[0] - restored_at:.2f} mission s after the restore "
                  f"({(after[0] - restored_at) / warp * 1000:.0f} ms wall)")

# Stale, then fresh: comms' APPCAST on the shoreside log.
comms = [r for r in rows(f"{work}/appcast.csv") if r["app"] == "comms"]
stale = [(mission_t(r), "stale vessel: cedar" in r["warnings"]) for r in comms]
went_stale = next((t for t, s in stale if t >= cut_at and s), None)
fresh = next((t for t, s in stale if went_stale is not None and t > max(went_stale, restored_at) and not s), None)
if went_stale is None:
    problems.append("comms never reported cedar stale during the cut")
else:
    print(f"detection delay: comms reports cedar stale {went_stale - cut_at:.1f} mission s after the cut "
          f"(stale_time 5 s, APPCAST every {statistics.median(b - a for (a, _), (b, _) in zip(stale, stale[1:])):.1f} s)")
if fresh is None:
    problems.append("comms never reported cedar fresh after the restore")
else:
    print(f"fresh again: comms' first APPCAST without cedar stale {fresh - restored_at:.1f} mission s after the restore")
false_stale = [t for t, s in stale if s and not cut_at <= t <= restored_at + 10]
if false_stale:
    problems.append(f"comms reported cedar stale outside the cut, at {false_stale[:5]}")
for p in problems:
    print("PROBLEM:", p, file=sys.stderr)
sys.exit(1 if problems else 0)
