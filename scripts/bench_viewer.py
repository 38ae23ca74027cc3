#!/usr/bin/env python3
"""The viewer's costs (scripts/bench_viewer.sh runs this in a network namespace of its own).

    bench_viewer.py BIN_DIR SRC_DIR WORK [SECONDS]

Prints, at warp 10: the viewer's CPU (share of one core, from /proc over SECONDS of wall time
with one page connected), frames and bytes per second that page gets, for the live five-vessel
launch and for the shoreside bus traffic of 5 and 50 vessels (bench_viewer_load); then the
page's frame rate in headless Chromium with 50 vessels and about 10,000 trail points.
Printed, never asserted.
"""
import json
import os
import subprocess
import sys
import threading
import time

SRC = sys.argv[2] if len(sys.argv) > 2 else "."
sys.path.insert(0, os.path.join(SRC, "tests", "integration"))
from webclient import Browser, WebSocket  # noqa: E402

WARP = 10
TICK = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK  # utime + stime


def wait_file(path, timeout=20, log=None):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if os.path.exists(path) and os.path.getsize(path) > 0:
            return
        time.sleep(0.05)
    raise SystemExit(f"{path} did not appear within {timeout} s" + (f": {open(log).read()[-500:]}" if log else ""))


class Page(threading.Thread):
    """A page on /ws that reads everything and counts it."""

    def __init__(self, url):
        super().__init__(daemon=True)
        self.ws = WebSocket(url.replace("http://", "ws://").rstrip("/") + "/ws")
        self.snapshot = json.loads(self.ws.recv())
        self.frames = self.bytes = 0
        self.counting = False
        self.start()

    def run(self):
        try:
            while True:
                m = self.ws.recv()
                if self.counting:
                    self.frames += 1
                    self.bytes += len(m)
        except Exception:
            pass


def measure(pid, url, seconds):
    page = Page(url)
    time.sleep(2)
    page.counting = True
    c0, t0 = cpu_seconds(pid), time.time()
    time.sleep(seconds)
    c1, t1 = cpu_seconds(pid), time.time()
    page.counting = False
    wall = t1 - t0
    return {"cpu": 100 * (c1 - c0) / wall, "fps": page.frames / wall, "bps": page.bytes / wall,
            "snapshot": len(json.dumps(page.snapshot))}


def synthetic_mission(work, n):
    path = os.path.join(work, f"fleet{n}.yaml")
    with open(path, "w") as f:
        f.write(f"name: viewer-bench\nid: viewer-bench\nshoreside_port: 7650\nduration: 100000\n"
                f"shoreside:\n  comms: {{comms_range: 500}}\n  viewer: {{port: 0, trail: 200}}\nvessels:\n")
        for i in range(n):
            f.write(f"  - {{name: v{i:03d}, port: {7651 + i}}}\n")
    return path


def synthetic(bin_dir, work, n, seconds, browser_too=False, comms_range=500, profile=False):
    mission = synthetic_mission(work, n)
    url_file = os.path.join(work, f"viewer{n}_{comms_range}.json")
    if os.path.exists(url_file):
        os.remove(url_file)
    wall0 = time.time() + 0.5
    log = open(os.path.join(work, f"viewer{n}.log"), "w")
    viewer = subprocess.Popen([os.path.join(bin_dir, "forehand-viewer"), mission, "--warp", str(WARP), "--wall0", f"{wall0:.6f}",
                               "--token", "bench", "--url-file", url_file], stdout=log, stderr=log)
    load = subprocess.Popen([os.path.join(bin_dir, "bench_viewer_load"), "--vessels", str(n), "--port", "7650", "--warp", str(WARP),
                             "--wall0", f"{wall0:.6f}", "--duration", str(seconds + 120), "--comms-range", str(comms_range)],
                            stdout=subprocess.PIPE, text=True)
    try:
        wait_file(url_file, log=log.name)
        url = json.load(open(url_file))["url"]
        time.sleep(3)
        if profile:
            return perf_top(viewer.pid, url, work, seconds), None
        r = measure(viewer.pid, url, seconds)
        fps = None
        if browser_too:
            fps = page_frame_rate(work, url, n, wall0)
        return r, fps
    finally:
        load.terminate()
        viewer.terminate()
        out, _ = load.communicate(timeout=20)
        viewer.wait(timeout=20)
        print(f"    ({out.strip()} on the shoreside bus)", flush=True)


def perf_top(pid, url, work, seconds):
    """Where the viewer's CPU goes (perf record -g), its top symbols by own time."""
    page = Page(url)
    data = os.path.join(work, "perf.data")
    subprocess.run(["perf", "record", "-g", "-o", data, "-p", str(pid), "--", "sleep", str(seconds)],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    page.counting = False
    out = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio"],
                         capture_output=True, text=True).stdout
    rows = [ln.split()[:1] + [" ".join(ln.split()[2:3])] for ln in out.splitlines() if ln.strip() and ln.strip()[0].isdigit()]
    return rows[:15]


def page_frame_rate(work, url, n, wall0):
    # Trails of 200 mission s (the mission's viewer.trail) at one point a second: wait until the
    # fleet has sailed that long, so the page draws about n x 200 points.
    time.sleep(max(0.0, wall0 + 200 / WARP + 2 - time.time()))
    probe = WebSocket(url.replace("http://", "ws://").rstrip("/") + "/ws").recv_json()
    points = sum(len(v["t"]) for v in probe["vessels"])
    b = Browser(work)
    try:
        b.navigate(url + "?token=bench")
        b.wait_for(f"document.querySelectorAll('#fleet li[data-vessel]').length === {n}", what=f"{n} vessels")
        time.sleep(3)
        # The browser's own frame count (requestAnimationFrame) while the page redraws each frame
        # (comms pulses keep it animating): a page slower than the display drops frames.
        rate = b.evaluate("new Promise(done => { let n = 0; const t0 = performance.now();"
                          " const f = () => { n++; const dt = performance.now() - t0;"
                          " if (dt < 5000) requestAnimationFrame(f); else done(n * 1000 / dt); }; requestAnimationFrame(f); })")
        draw = b.evaluate("document.getElementById('perf').textContent")
        b.screenshot(os.path.join(work, f"fleet{n}.png"))
    finally:
        b.close()
    return {"fps": rate, "draw": draw, "points": points}


def real_five(bin_dir, src, work, seconds):
    mission = os.path.join(src, "missions", "fleet", "five.yaml")
    run = os.path.join(work, "five")
    env = dict(os.environ, FOREHAND_STATE_DIR=os.path.join(work, "state"))
    launch = subprocess.Popen([os.path.join(bin_dir, "forehand"), "launch", mission, "--warp", str(WARP), "--duration", "3000",
                               "--out", run, "-q"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        subprocess.run([os.path.join(bin_dir, "forehand"), "deploy", mission, "--timeout", "10"], env=env,
                       stdout=subprocess.DEVNULL, check=True)
        wait_file(os.path.join(run, "viewer.json"))
        pid = [p["pid"] for p in json.load(open(os.path.join(run, "launch.json")))["processes"] if p["app"] == "viewer"][0]
        url = json.load(open(os.path.join(run, "viewer.json")))["url"]
        time.sleep(3)
        result = measure(pid, url, seconds)
    finally:
        launch.terminate()
        launch.wait(timeout=60)
    result["bus"] = shoreside_bus_rates(bin_dir, os.path.join(run, "logs", "shoreside.lcmlog"))
    return result


def shoreside_bus_rates(bin_dir, log):
    """Messages a wall second on the shoreside bus, by channel, from its log (the logger hears all)."""
    info = json.loads(subprocess.run([os.path.join(bin_dir, "forehand"), "log", "info", log, "--json"], check=True,
                                     capture_output=True, text=True).stdout)
    span = (info["last_t"] - info["first_t"]) / WARP
    return {"all": info["events"] / span, **{c: v["count"] / span for c, v in info["channels"].items()}}


def row(label, n, r):
    print(f"{label:<34} {n:>7} {r['cpu']:>10.2f} {r['fps']:>9.1f} {r['bps'] / 1024:>12.1f} {r['snapshot'] / 1024:>13.1f}", flush=True)


def main():
    bin_dir, src, work = sys.argv[1], sys.argv[2], sys.argv[3]
    seconds = float(sys.argv[4]) if len(sys.argv) > 4 else 20
    if len(sys.argv) > 5 and sys.argv[5].startswith("profile"):
        n = int(sys.argv[5][len("profile"):] or 50)
        print(f"viewer with the bus traffic of {n} vessels at warp {WARP}, perf over {seconds:.0f} s; "
              f"{time.strftime('%Y-%m-%d', time.gmtime())} on {os.cpu_count()} cores (own time by symbol)", flush=True)
        rows, _ = synthetic(bin_dir, work, n, seconds, profile=True)
        for pct, sym in rows:
            print(f"  {pct:>7}  {sym}")
        return
    print(f"viewer at warp {WARP}, {seconds:.0f} s of wall time per measurement, one page connected; "
          f"{time.strftime('%Y-%m-%d', time.gmtime())} on {os.cpu_count()} cores", flush=True)
    print(f"{'fleet':<34} {'vessels':>7} {'CPU %core':>10} {'frames/s':>9} {'KiB/s/page':>12} {'snapshot KiB':>13}")
    # The synthetic rows first: right after the real launch's 35 processes stop, the 5-vessel
    # viewer measured 3.4-5.7 % instead of 0.8-0.9 % (the launch's teardown still loads the machine).
    r, _ = synthetic(bin_dir, work, 5, seconds)
    row("bus traffic of 5 vessels", 5, r)
    r, fps = synthetic(bin_dir, work, 50, seconds, browser_too=True)
    row("bus traffic of 50 vessels", 50, r)
    r, _ = synthetic(bin_dir, work, 50, seconds, comms_range=0)
    row("  the same without relays", 50, r)
    five = real_five(bin_dir, src, work, seconds)
    row("five.yaml, real launch (35 procs)", 5, five)
    print("    (shoreside log: " + f"{five['bus']['all']:.0f} messages a wall second: " +
          ", ".join(f"{c} {n:.0f}" for c, n in five["bus"].items() if c != "all") + ")")
    print(f"page in headless Chromium, 50 vessels, {fps['points']} trail points: {fps['fps']:.1f} frames/s ({fps['draw']} per frame, "
          "redrawing every frame)")


if __name__ == "__main__":
    main()
