#!/usr/bin/env python3
"""Recorded AIS ships in the live viewer (tests/integration/viewer_ais.sh):

    viewer_ais.py WORK ADDRESS TOKEN

The page (headless Chromium): every ais_<MMSI> row is tagged "AIS contact", shows its MMSI (and
the recording's ship name) and has no button; nelson's row and the "all vessels" row have DEPLOY, RETURN, STATION and ALLSTOP. The
protocol (the viewer's WebSocket): the snapshot marks the recorded ships not commandable; a command
to one is refused ("not commandable", naming the ship and its MMSI); DEPLOY to "all" is
acknowledged by nelson alone and no recorded ship is left unanswered.
"""
import os
import re
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
from webclient import Browser, WebSocket  # noqa: E402

VERBS = ["DEPLOY", "RETURN", "STATION", "ALLSTOP"]


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def page(work, address):
    b = Browser(work)
    try:
        b.navigate(address)
        b.wait_for("document.querySelectorAll('#fleet li[data-vessel^=\"ais_\"]').length >= 2", timeout=60, what="two recorded ships")
        b.wait_for("!!document.querySelector('#fleet li[data-vessel=\"nelson\"]')", what="nelson's row")
        rows = b.evaluate("[...document.querySelectorAll('#fleet li')].map(li => [li.dataset.vessel || '', "
                          "[...li.querySelectorAll('button')].map(x => x.textContent), "
                          "(li.querySelector('.contact') || {}).textContent || '', (li.querySelector('.state') || {}).textContent || '', li.textContent])")
        b.screenshot(f"{work}/ais_viewer.png")
    finally:
        b.close()
    ships = 0
    for name, buttons, tag, state, text in rows:
        if name.startswith("ais_"):
            ships += 1
            mmsi = name[4:]
            if buttons:
                fail(f"{name}: command buttons {buttons} on a recorded ship")
            if tag != "AIS contact" or not state.startswith(f"MMSI {mmsi}"):
                fail(f"{name}: shown as '{tag}' / '{state}'")
        elif name == "nelson" or (not name and "all vessels" in text):
            if buttons != VERBS:
                fail(f"{name or 'all vessels'}: buttons {buttons}")
        else:
            fail(f"unexpected row {name!r}: {text}")
    print(f"  page: {ships} recorded ships shown as AIS contacts without buttons; nelson and 'all vessels' with {', '.join(VERBS)}")


def protocol(address, token):
    base = address.split("?")[0].rstrip("/")
    ws = WebSocket(base.replace("http://", "ws://") + "/ws")
    snap = ws.recv_json()
    if snap.get("type") != "snapshot":
        fail(f"first frame: {snap.get('type')}")
    ships = [v for v in snap["vessels"] if v["name"].startswith("ais_")]
    nelson = [v for v in snap["vessels"] if v["name"] == "nelson"]
    if not ships or not nelson:
        fail(f"snapshot vessels: {[v['name'] for v in snap['vessels']]}")
    if nelson[0].get("commandable", True) is not True or any(v.get("commandable") is not False or v["contact"]["kind"] != "AIS" for v in ships):
        fail("the snapshot does not mark the recorded ships as AIS contacts that take no commands")
    ship = ships[0]
    ws.send(f'{{"type":"command","id":7,"token":"{token}","verb":"ALLSTOP","vessel":"{ship["name"]}"}}')
    ws.send(f'{{"type":"command","id":8,"token":"{token}","verb":"DEPLOY","vessel":"all"}}')
    replies, acks, notes = {}, [], []
    deadline = time.time() + 5  # the viewer resends for 3 s before it calls a command unanswered
    while time.time() < deadline:
        m = ws.recv_json()
        if m.get("type") == "reply":
            replies[m.get("id")] = m
        elif m.get("type") == "delta":
            acks += m["acks"]
            notes += m["notes"]
    ws.close()
    r = replies.get(7)
    want = f"'{ship['name']}' is a recorded AIS contact (MMSI {ship['contact']['mmsi']}"
    if not r or r["ok"] or r.get("category") != "not commandable" or not r["reason"].startswith(want):
        fail(f"command to {ship['name']}: {r}")
    if not replies.get(8, {}).get("ok"):
        fail(f"DEPLOY to all: {replies.get(8)}")
    if sorted({a["vessel"] for a in acks if a["verb"] == "DEPLOY"}) != ["nelson"]:
        fail(f"DEPLOY to all acknowledged by {[a['vessel'] for a in acks]}")
    if any(re.search(r"no acknowledgement", n["text"]) for n in notes):
        fail(f"unanswered: {[n['text'] for n in notes]}")
    print(f"  protocol: '{r['reason']}'; DEPLOY to all acknowledged by nelson only")


if __name__ == "__main__":
    work, address, token = sys.argv[1:4]
    page(work, address)
    protocol(address, token)
