#!/usr/bin/env python3
"""Bad input on the viewer's HTTP and WebSocket (tests/integration/viewer.sh):

    viewer_protocol.py ADDRESS TOKEN

Every bad request gets a clear refusal (an HTTP status, or a reply naming the field) and the
viewer goes on serving; its appcast counts what it refused.
"""
import json
import os
import socket
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
from webclient import WebSocket, WebSocketClosed  # noqa: E402


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def http(host, port, request):
    s = socket.create_connection((host, port), timeout=10)
    s.sendall(request)
    data = b""
    try:
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            data += chunk
            if b"\r\n\r\n" in data:
                head, body = data.split(b"\r\n\r\n", 1)
                length = [ln for ln in head.split(b"\r\n") if ln.lower().startswith(b"content-length:")]
                if length and len(body) >= int(length[0].split(b":")[1]):
                    break
    except socket.timeout:
        pass
    s.close()
    return data.split(b"\r\n", 1)[0].decode(errors="replace")


def next_reply(ws):
    """The next reply frame, skipping deltas."""
    deadline = time.time() + 10
    while time.time() < deadline:
        m = ws.recv_json()
        if m.get("type") == "reply":
            return m
    fail("no reply within 10 s")


def main(address, token):
    base = address.split("?")[0].rstrip("/")
    host, port = base.split("//")[1].split(":")
    port = int(port)
    ws_url = base.replace("http://", "ws://") + "/ws"
    hp = f"{host}:{port}"

    # HTTP: only GET of the page, only this machine's name for the server.
    cases = [
        (f"GET / HTTP/1.1\r\nHost: {hp}\r\n\r\n", "200"),
        (f"GET /etc/passwd HTTP/1.1\r\nHost: {hp}\r\n\r\n", "404"),
        (f"POST / HTTP/1.1\r\nHost: {hp}\r\nContent-Length: 2\r\n\r\n{{}}", "405"),
        (f"GET / HTTP/1.1\r\nHost: evil.example:{port}\r\n\r\n", "403"),
        (f"GET /ws HTTP/1.1\r\nHost: {hp}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\n"
         f"Sec-WebSocket-Version: 13\r\nOrigin: http://evil.example\r\n\r\n", "403"),
        (f"GET /other HTTP/1.1\r\nHost: {hp}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: AAAAAAAAAAAAAAAAAAAAAA==\r\n"
         f"Sec-WebSocket-Version: 13\r\n\r\n", "404"),
        ("\x00\x01garbage that is no HTTP at all\r\n\r\n", ""),
    ]
    for request, want in cases:
        status = http(host, port, request.encode())
        shown = request.splitlines()[0][:50]
        print(f"  HTTP {shown!r}: {status or '(closed)'}")
        if want and want not in status:
            fail(f"{shown!r}: got {status!r}, want {want}")
        if not want and status.startswith("HTTP/1.1 2"):
            fail(f"garbage got a success: {status}")

    # WebSocket frames: each refused with a reason naming what is wrong.
    ws = WebSocket(ws_url)
    if ws.recv_json().get("type") != "snapshot":
        fail("the first frame is not a snapshot")
    frames = [
        ("not json", "malformed", "not JSON"),
        ("[1, 2]", "malformed", "not a JSON object"),
        ('{"id": 3}', "malformed", "type"),
        ('{"id": "x", "type": "command"}', "malformed", "'id'"),
        ('{"type": "launch_missiles", "id": 4, "token": "%s"}' % token, "unknown command", "launch_missiles"),
        ('{"type": "command", "id": 5, "verb": "ALLSTOP", "vessel": "abe"}', "bad token", "token"),
        ('{"type": "command", "id": 6, "token": "wrong", "verb": "ALLSTOP", "vessel": "abe"}', "bad token", "wrong token"),
        ('{"type": "command", "id": 7, "token": "%s", "verb": "SELFDESTRUCT", "vessel": "abe"}' % token, "unknown command", "SELFDESTRUCT"),
        ('{"type": "command", "id": 8, "token": "%s", "verb": "ALLSTOP", "vessel": "zed"}' % token, "unknown vessel", "zed"),
        ('{"type": "command", "id": 9, "token": "%s", "verb": "ALLSTOP"}' % token, "malformed", "vessel"),
        ('{"type": "point", "id": 10, "token": "%s", "name": "p", "x": "east", "y": 1}' % token, "malformed", "'x'"),
        ('{"type": "point", "id": 11, "token": "%s", "name": "p", "x": 1e300, "y": 1}' % token, "bad value", "'x'"),
        ('{"type": "point", "id": 12, "token": "%s", "name": "", "x": 1, "y": 1}' % token, "malformed", "name"),
    ]
    for text, category, reason in frames:
        ws.send(text)
        r = next_reply(ws)
        print(f"  {text[:60]!r}: {r.get('category')}: {r.get('reason')}")
        if r.get("ok") is not False or r.get("category") != category or reason not in r.get("reason", ""):
            fail(f"{text!r}: reply {r}, want a refusal '{category}' naming {reason!r}")
    # A good point goes through, and a binary frame is dropped without a reply.
    ws.send(b"\x00\x01\x02", opcode=0x2)
    ws.send(json.dumps({"type": "point", "id": 13, "token": token, "name": "rendezvous", "x": 12.5, "y": -40}))
    r = next_reply(ws)
    if r.get("ok") is not True or r.get("id") != 13:
        fail(f"a good point was not accepted: {r}")
    # An oversized frame closes that connection only.
    ws.send("x" * 70000)
    try:
        for _ in range(200):
            ws.recv()
        fail("a 70 kB frame did not close the connection")
    except (WebSocketClosed, OSError) as e:
        print(f"  70 kB frame: connection closed ({e})")

    # The viewer goes on: a new page gets a snapshot with the point, and the viewer's appcast
    # (in that snapshot, about a wall second later) counts the refusals.
    deadline = time.time() + 15
    warnings = []
    while time.time() < deadline:
        ws2 = WebSocket(ws_url)
        snap = ws2.recv_json()
        ws2.close()
        if not any(v["label"] == "rendezvous" and v["vessel"] == "shoreside" for v in snap["visuals"]):
            fail("the sent point is not in a new page's snapshot")
        cast = [a for a in snap["appcasts"] if a["node"] == "shoreside" and a["app"] == "viewer"]
        warnings = cast[0]["warnings"] if cast else []
        text = " ".join(warnings)
        if "bad token 2" in text and "malformed 7" in text and "binary frame" in text and "64 KiB" in text:
            break
        time.sleep(0.5)
    print("  viewer appcast warnings: " + " | ".join(warnings))
    text = " ".join(warnings)
    for want in ("bad token 2", "malformed 7", "unknown command 2", "unknown vessel 1", "bad value 1", "binary frame",
                 "64 KiB", "Host not allowed", "another origin", "HTTP method other than GET", "HTTP path not found"):
        if want not in text:
            fail(f"the viewer's appcast does not count '{want}': {warnings}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
    print("ok")
