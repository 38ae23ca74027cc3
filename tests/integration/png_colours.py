#!/usr/bin/env python3
"""Counts the pixels of given colours in a PNG screenshot; standard library only (zlib, struct).

    png_colours.py SHOT.png '#1f5fd6' '#8e24aa' ...   -> one line per colour: "#1f5fd6 1234"

A pixel counts when every channel is within TOLERANCE of the colour: anti-aliased line edges
blend into the background, but the core of a 2.5 px line keeps the exact colour.
"""
import collections
import struct
import sys
import zlib

TOLERANCE = 12


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG file")
    pos, idat, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = header
    channels = {2: 3, 6: 4}.get(colour_type)
    if depth != 8 or channels is None or interlace:
        raise SystemExit(f"{path}: unsupported PNG (depth {depth}, colour type {colour_type}, interlace {interlace})")
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        unfilter(kind, line, prev, channels)
        rows.append(line)
        prev = line
    return width, height, channels, rows


def unfilter(kind, line, prev, bpp):
    n = len(line)
    if kind == 0:
        return
    if kind == 1:
        for i in range(bpp, n):
            line[i] = (line[i] + line[i - bpp]) & 0xFF
    elif kind == 2:
        for i in range(n):
            line[i] = (line[i] + prev[i]) & 0xFF
    elif kind == 3:
        for i in range(n):
            left = line[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
    elif kind == 4:
        for i in range(n):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line[i] = (line[i] + pred) & 0xFF
    else:
        raise SystemExit(f"bad PNG filter type {kind}")


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    width, height, channels, rows = read_png(sys.argv[1])
    targets = []
    for c in sys.argv[2:]:
        h = c.lstrip("#")
        targets.append((c, int(h[0:2], 16), int(h[2:4], 16), int(h[4:6], 16)))
    # Count each distinct colour once, then match the (few thousand) distinct colours.
    seen = collections.Counter()
    for line in rows:
        seen.update(bytes(line[i:i + 3]) for i in range(0, width * channels, channels))
    counts = {c: 0 for c, *_ in targets}
    for (r, g, b), n in seen.items():
        for c, tr, tg, tb in targets:
            if abs(r - tr) <= TOLERANCE and abs(g - tg) <= TOLERANCE and abs(b - tb) <= TOLERANCE:
                counts[c] += n
    print(f"size {width}x{height}")
    for c, *_ in targets:
        print(c, counts[c])


if __name__ == "__main__":
    main()
