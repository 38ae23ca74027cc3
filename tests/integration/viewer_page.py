#!/usr/bin/env python3
"""The live viewer's page in headless Chromium, driven as a user would (tests/integration/viewer.sh).

    viewer_page.py live WORK ADDRESS PID   five vessels move between two screenshots; ALLSTOP for abe
                                           shows its acknowledgement and abe stops while the rest go on;
                                           then PID (abe's sim) is killed and abe turns grey, "stale"
    viewer_page.py replay WORK URL T CSV   the replay page opened at #t=T shows each vessel where the
                                           log has it (CSV: vessel,x,y of the log at T)

Only what a user sees or does: clicks at an element's place, the page's text, screenshot pixels.
"""
import json
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
from png_colours import read_png  # noqa: E402
from webclient import Browser, WebSocket  # noqa: E402

TOLERANCE = 12


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def own_changes(pa, pb, colour, colours):
    """Pixels of `colour` in one shot and not the other, leaving out those another vessel's colour
    takes in either: another vessel's trail drawn over (or expiring off) this one's is not this
    vessel moving."""
    others = set()
    for c in colours:
        if c != colour:
            others |= pa[c] | pb[c]
    return len((pa[colour] ^ pb[colour]) - others)


def pixels_by_colour(path, colours):
    """{colour: coordinates of the pixels within TOLERANCE of it} for '#rrggbb' colours, one pass."""
    targets = [(c, tuple(int(c[i:i + 2], 16) for i in (1, 3, 5))) for c in colours]
    width, height, channels, rows = read_png(path)
    out = {c: set() for c in colours}
    cache = {}
    for y, row in enumerate(rows):
        for x in range(width):
            p = bytes(row[x * channels:x * channels + 3])
            hit = cache.get(p)
            if hit is None:
                hit = cache[p] = next((c for c, t in targets if all(abs(p[k] - t[k]) <= TOLERANCE for k in range(3))), "")
            if hit:
                out[hit].add((x, y))
    return out


STATE = re.compile(r"x (-?[0-9.]+), y (-?[0-9.]+) \u00b7 (-?[0-9.]+) m/s")


def fleet_states(b):
    """{vessel: (x, y, speed, text)} from the Fleet panel's rows."""
    rows = b.evaluate("[...document.querySelectorAll('#fleet li[data-vessel]')].map(li => "
                      "[li.dataset.vessel, li.querySelector('.state').textContent, li.className])")
    out = {}
    for name, text, cls in rows:
        m = STATE.search(text)
        out[name] = (float(m.group(1)), float(m.group(2)), float(m.group(3)), text, cls) if m else (None, None, None, text, cls)
    return out


def colours_from_snapshot(address):
    """Vessel colours as the server gives them to every page (the first frame on /ws)."""
    base = address.split("?")[0].rstrip("/")
    ws = WebSocket(base.replace("http://", "ws://") + "/ws")
    snap = ws.recv_json()
    ws.close()
    if snap.get("type") != "snapshot":
        fail(f"first frame is not a snapshot: {snap.get('type')}")
    return {v["name"]: v["colour"] for v in snap["vessels"]}


def live(work, address, abe_sim_pid):
    colours = colours_from_snapshot(address)
    if len(colours) != 5:
        fail(f"want 5 vessels in the snapshot, got {sorted(colours)}")
    b = Browser(work)
    try:
        b.navigate(address)
        b.wait_for("document.querySelectorAll('#fleet li[data-vessel]').length === 5 && "
                   "[...document.querySelectorAll('#fleet li[data-vessel] .state')].every(s => / m\\/s/.test(s.textContent))",
                   what="five vessels with their speed")
        b.wait_for("document.getElementById('link').textContent === 'connected'", what="the connection up")
        time.sleep(1.0)
        shot1, shot2 = os.path.join(work, "live1.png"), os.path.join(work, "live2.png")
        b.screenshot(shot1)
        time.sleep(2.5)
        b.screenshot(shot2)
        moved_before = {}
        px1, px2 = pixels_by_colour(shot1, colours.values()), pixels_by_colour(shot2, colours.values())
        for name, colour in colours.items():
            p1, p2 = px1[colour], px2[colour]
            moved = moved_before[name] = own_changes(px1, px2, colour, colours.values())
            print(f"  {name} {colour}: {len(p1)} -> {len(p2)} pixels, {moved} changed")
            if len(p1) < 60 or len(p2) < 60:
                fail(f"{name} ({colour}) barely drawn: {len(p1)} and {len(p2)} pixels")
            if moved < 20:
                fail(f"{name} did not move between the screenshots ({moved} pixels changed)")

        # ALLSTOP for abe, by its button in the Fleet panel.
        b.click_selector('#fleet li[data-vessel="abe"] button[data-verb="ALLSTOP"]')
        try:
            ack = b.wait_for("[...document.querySelectorAll('#acks li')].map(li => li.textContent)"
                             ".find(t => t.includes('abe: ALLSTOP acknowledged, mode INACTIVE'))",
                             timeout=15, what="abe's ALLSTOP acknowledgement")
        except TimeoutError as e:
            b.screenshot(os.path.join(work, "no_ack.png"))
            acks = b.evaluate("document.getElementById('acks').innerText")
            link = b.evaluate("document.getElementById('link').textContent")
            fail(f"{e}; the Commands list shows: {acks!r}, link: {link!r}")
        print(f"  ack shown: {ack}")
        deadline = time.time() + 30
        while time.time() < deadline:
            st = fleet_states(b)
            if st["abe"][2] is not None and st["abe"][2] < 0.05:
                break
            time.sleep(0.5)
        st = fleet_states(b)
        print("  after ALLSTOP: " + "; ".join(f"{n}: {s[3]}" for n, s in st.items()))
        if st["abe"][2] is None or st["abe"][2] >= 0.05:
            fail(f"abe did not stop: {st['abe'][3]}")
        if "ACTIVE:" in st["abe"][3] or "allstop" not in st["abe"][3]:
            fail(f"abe does not show its all-stop: {st['abe'][3]}")
        for name in colours:
            if name != "abe" and (st[name][2] is None or st[name][2] < 0.3 or "ACTIVE:" not in st[name][3]):
                fail(f"{name} should go on: {st[name][3]}")
        # Hold the map still, as a user watching one vessel would: a drag on it ends the page's
        # fitting of the whole fleet (else nelson leaving the view between the shots moves every
        # vessel's pixels, abe's too).
        r = b.evaluate("(() => { const r = document.getElementById('map').getBoundingClientRect();"
                       " return [r.left + r.width / 2, r.top + 0.9 * r.height]; })()")
        b.drag(r[0], r[1], r[0] + 12, r[1])
        # The Fit button shows the hold; then two animation frames, so the panned view is drawn
        # before the first shot (a loaded machine may take longer than a fixed pause).
        b.wait_for("document.getElementById('fit').getAttribute('aria-pressed') === 'false'", timeout=10,
                   what="the view held after the drag (Fit no longer pressed)")
        frames = "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(() => r(true))))"
        b.evaluate(frames)
        shot3, shot4 = os.path.join(work, "live3.png"), os.path.join(work, "live4.png")
        # A warning line appearing in the header between the shots makes the map shorter and
        # moves every vessel's pixels, abe's too: take the pair again with the map the same size.
        box = "(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return [r.width, r.height]; })()"
        for attempt in range(3):
            box3 = b.evaluate(box)
            b.screenshot(shot3)
            st3 = fleet_states(b)
            time.sleep(2.5)
            b.evaluate(frames)
            b.screenshot(shot4)
            st4 = fleet_states(b)
            box4 = b.evaluate(box)
            if box3 == box4:
                break
            print(f"  the map changed size between the shots ({box3} -> {box4}): again")
        if b.evaluate("document.getElementById('fit').getAttribute('aria-pressed')") != "false":
            fail("the view went back to fitting the fleet by itself between the shots")
        px3, px4 = pixels_by_colour(shot3, colours.values()), pixels_by_colour(shot4, colours.values())
        for name, colour in colours.items():
            moved = own_changes(px3, px4, colour, colours.values())
            dist = ((st4[name][0] - st3[name][0]) ** 2 + (st4[name][1] - st3[name][1]) ** 2) ** 0.5
            print(f"  after ALLSTOP {name}: {moved} pixels changed (before: {moved_before[name]}), moved {dist:.2f} m")
            if name == "abe":
                # Another vessel's label passing over abe's trail still changes a few of its pixels.
                if dist > 0.05 or moved > 0.35 * moved_before[name]:
                    fail(f"abe still moves: {dist:.2f} m, {moved} pixels changed against {moved_before[name]} before the ALLSTOP")
            elif dist < 1.0 or moved < 20:
                fail(f"{name} stopped too: {dist:.2f} m, {moved} pixels changed")

        # abe falls silent (its sim, which sends its node reports, dies): grey, "stale N s".
        os.kill(abe_sim_pid, 9)
        text = b.wait_for("(() => { const li = document.querySelector('#fleet li[data-vessel=\"abe\"]');"
                          " return li.classList.contains('stale') && / stale [0-9]+ s/.test(li.textContent) && li.textContent; })()",
                          timeout=20, what="abe shown stale")
        print(f"  abe silent: {text}")
        before = pixels_by_colour(os.path.join(work, "live4.png"), ["#9aa0a6", colours["abe"]])
        b.screenshot(os.path.join(work, "live5.png"))
        after = pixels_by_colour(os.path.join(work, "live5.png"), ["#9aa0a6", colours["abe"]])
        gone = len(before[colours["abe"]]) - len(after[colours["abe"]])
        greyed = len(after["#9aa0a6"]) - len(before["#9aa0a6"])
        print(f"  abe's colour: {len(before[colours['abe']])} -> {len(after[colours['abe']])} pixels; "
              f"stale grey: {len(before['#9aa0a6'])} -> {len(after['#9aa0a6'])}")
        # Its trail and icon turn grey; its swatch in the list and its route's next point keep the colour.
        if gone < 0.3 * len(before[colours["abe"]]) or greyed < 0.5 * gone:
            fail("abe is not drawn grey once stale")
    finally:
        b.close()


def replay(work, url, t, csv_path):
    expected = {}
    with open(csv_path) as f:
        for line in f:
            name, x, y = line.strip().split(",")
            expected[name] = (float(x), float(y))
    b = Browser(work)
    try:
        b.navigate(f"{url}#t={t}")
        b.wait_for("document.body.dataset.ready === '1'", what="the replay drawn")
        st = fleet_states(b)
        b.screenshot(os.path.join(work, "replay.png"))
        for name, (x, y) in expected.items():
            if name not in st or st[name][0] is None:
                fail(f"replay at t={t}: no position shown for {name}: {st.get(name)}")
            dx, dy = st[name][0] - x, st[name][1] - y
            print(f"  replay t={t} {name}: page ({st[name][0]}, {st[name][1]}), log ({x:.2f}, {y:.2f})")
            if abs(dx) > 1.0 or abs(dy) > 1.0:
                fail(f"replay at t={t}: {name} shown at ({st[name][0]}, {st[name][1]}), the log has ({x:.2f}, {y:.2f})")
        clock = b.evaluate("document.getElementById('clock').textContent")
        if not clock.startswith(f"t = {float(t):.1f} s"):
            fail(f"replay clock shows '{clock}', want t = {t}")
    finally:
        b.close()


if __name__ == "__main__":
    if len(sys.argv) >= 5 and sys.argv[1] == "live":
        live(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    elif len(sys.argv) >= 6 and sys.argv[1] == "replay":
        replay(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5])
    else:
        print(__doc__)
        sys.exit(2)
    print("ok")
