#!/usr/bin/env python3
"""The replay page's density layer in headless Chromium (tests/integration/replay_density.sh).

    replay_density.py WORK PAGE.html

The page opens with the layer on: the screenshot holds the layer's colours (each occupied cell's
colour on the page's scale, as drawn: 70 % over the white map, and under the lane's grey fill) on
many pixels; a click on the "density" checkbox takes them all away; a second click brings back the
very same picture. The legend states the grid the page was given. Only clicks, the page's text and
screenshot pixels, as the viewer tests.
"""
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(__file__))
from png_colours import read_png  # noqa: E402
from webclient import Browser  # noqa: E402

TOLERANCE = 12


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def hexrgb(c):
    return tuple(int(c[i:i + 2], 16) for i in (1, 3, 5))


def page_colour(palette, u):
    """The page's colour for u in [0, 1]: linear between the palette's stops."""
    f = min(max(u, 0.0), 1.0) * (len(palette) - 1)
    k = min(int(math.floor(f)), len(palette) - 2)
    r = f - k
    a, b = hexrgb(palette[k]), hexrgb(palette[k + 1])
    return tuple(round(a[i] + r * (b[i] - a[i])) for i in range(3))


def layer_colours(d):
    """Every colour a cell can show: 70 % over white, also under the lane's 16 % grey fill."""
    peak, out = d["peak_cell_s"], set()
    for v in set(d["seconds"]):
        if v <= 0:
            continue
        c = page_colour(d["palette"], math.log1p(v) / math.log1p(peak) if peak > 1 else 1.0)
        on_white = tuple(0.7 * c[i] + 0.3 * 255 for i in range(3))
        out.add(on_white)
        out.add(tuple(0.84 * on_white[i] + 0.16 * (125, 135, 154)[i] for i in range(3)))
    return out


def count_layer_pixels(path, colours, box):
    width, height, channels, rows = read_png(path)
    x0, y0, x1, y1 = box
    cache, n = {}, 0
    for y in range(max(0, y0), min(height, y1)):
        row = rows[y]
        for x in range(max(0, x0), min(width, x1)):
            p = bytes(row[x * channels:x * channels + 3])
            hit = cache.get(p)
            if hit is None:
                hit = cache[p] = any(all(abs(p[k] - c[k]) <= TOLERANCE for k in range(3)) for c in colours)
            n += hit
    return n


def main(work, page):
    data = json.loads(re.search(r'<script id="fleet-data" type="application/json">(.*?)</script>', open(page).read(), re.S).group(1))
    d = data["density"]
    colours = layer_colours(d)
    b = Browser(work, width=1300, height=900)
    try:
        b.navigate("file://" + page)
        b.wait_for("document.body.dataset.ready === '1'", what="the page's script")
        if b.evaluate("document.body.dataset.density") != "on":
            fail("the density layer is not on when the page opens")
        note = b.evaluate("document.getElementById('densitynote').textContent")
        want = f"{d['nx']} \u00d7 {d['ny']} cells of {d['cell_m']:g} m, {d['occupied_cells']} occupied"
        if want not in note or f"{round(d['vessel_seconds'])} vessel-s" not in note:
            fail(f"legend says '{note}', the grid is {want}, {d['vessel_seconds']:.0f} vessel-s")
        r = b.evaluate("(() => { const r = document.getElementById('canvas').getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; })()")
        box = tuple(int(v) for v in r)
        b.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        b.screenshot(f"{work}/on.png")
        b.click_selector("#density")
        b.wait_for("document.body.dataset.density === 'off'", what="the layer switched off")
        b.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        b.screenshot(f"{work}/off.png")
        b.click_selector("#density")
        b.wait_for("document.body.dataset.density === 'on'", what="the layer switched on again")
        b.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        b.screenshot(f"{work}/on2.png")
    finally:
        b.close()
    on, off, on2 = (count_layer_pixels(f"{work}/{s}.png", colours, box) for s in ("on", "off", "on2"))
    print(f"  density layer pixels in the map: on {on}, off {off}, on again {on2}")
    if on < 2000:
        fail(f"only {on} pixels of the layer's colours with the layer on")
    if off > on // 100:
        fail(f"{off} pixels of the layer's colours remain with the layer off (on: {on})")
    if open(f"{work}/on.png", "rb").read() != open(f"{work}/on2.png", "rb").read() and abs(on2 - on) > on // 100:
        fail(f"switched on again: {on2} pixels, first {on}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
