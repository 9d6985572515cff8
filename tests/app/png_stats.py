#!/usr/bin/env python3
"""Prints what a PNG shows, for the report's browser test: width, height, the
number of distinct colours and the share of pixels that are not near-white.
Decodes 8-bit RGB and RGBA PNGs (what Chromium's --screenshot writes) with
the standard library only (zlib).

usage: png_stats.py FILE  ->  "width=W height=H colours=N non_white=F"
"""
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("not a PNG: " + path)
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour_type = header[:4]
    if depth != 8 or colour_type not in (2, 6):
        raise SystemExit("unsupported PNG: depth %d, colour type %d" % (depth, colour_type))
    bpp = 3 if colour_type == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def main():
    width, height, bpp, rows = decode(sys.argv[1])
    colours, non_white = set(), 0
    for line in rows:
        for x in range(0, len(line), bpp):
            rgb = line[x:x + 3]
            colours.add(rgb)
            if min(rgb) < 235:
                non_white += 1
    print("width=%d height=%d colours=%d non_white=%.4f"
          % (width, height, len(colours), non_white / float(width * height)))


if __name__ == "__main__":
    main()
