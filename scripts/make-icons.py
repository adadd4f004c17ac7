#!/usr/bin/env python3
"""Rasterises pvgrid's scalable icon into the PNG sizes the package installs.

    scripts/make-icons.py           writes resources/icons/hicolor/<N>x<N>/apps/<id>.png
    scripts/make-icons.py --check   fails when a committed PNG differs from what it would write

The source is resources/icons/hicolor/scalable/apps/<id>.svg. It holds flat <polygon> elements
only (fill="#rrggbb", optional fill-opacity), drawn in document order; anything else is an
error, so the SVG and the PNGs cannot drift apart silently. Standard library only (no PIL, no
ImageMagick): each polygon is scan-converted with 8 sub-rows per pixel and exact horizontal
coverage, composited with premultiplied alpha, and written as an 8-bit RGBA PNG without
time stamps, so the output is the same byte for byte on every run.
"""

import pathlib
import struct
import sys
import xml.etree.ElementTree as ElementTree
import zlib

APP_ID = "io.github.pvgrid.Workbench"
SIZES = (48, 128, 256)
SUB_ROWS = 8
ROOT = pathlib.Path(__file__).resolve().parent.parent
ICONS = ROOT / "resources" / "icons" / "hicolor"
SVG_NS = "{http://www.w3.org/2000/svg}"


def read_svg(path):
    """The view box size and the (points, rgb, opacity) polygons of the icon's SVG."""
    root = ElementTree.parse(path).getroot()
    box = [float(v) for v in root.get("viewBox").split()]
    if box[0] != 0 or box[1] != 0 or box[2] != box[3]:
        sys.exit(f"{path}: the viewBox must be a square starting at 0 0")
    polygons = []
    for element in root.iter():
        tag = element.tag.replace(SVG_NS, "")
        if tag in ("svg", "g"):
            continue
        if tag != "polygon":
            sys.exit(f"{path}: only <polygon> elements are rasterised, found <{tag}>")
        fill = element.get("fill")
        if not (fill and fill.startswith("#") and len(fill) == 7):
            sys.exit(f"{path}: a polygon needs fill=\"#rrggbb\"")
        rgb = tuple(int(fill[i : i + 2], 16) / 255.0 for i in (1, 3, 5))
        points = [tuple(float(v) for v in pair.split(",")) for pair in element.get("points").split()]
        polygons.append((points, rgb, float(element.get("fill-opacity", "1"))))
    return box[2], polygons


def coverage(points, size):
    """{(x, y): covered share of the pixel} for a convex polygon already scaled to pixels."""
    cover = {}
    edges = list(zip(points, points[1:] + points[:1]))
    top = max(0, int(min(p[1] for p in points) * SUB_ROWS))
    bottom = min(size * SUB_ROWS, int(max(p[1] for p in points) * SUB_ROWS) + 1)
    for sub_row in range(top, bottom):
        y = (sub_row + 0.5) / SUB_ROWS
        crossings = []
        for (x0, y0), (x1, y1) in edges:
            if (y0 <= y < y1) or (y1 <= y < y0):
                crossings.append(x0 + (y - y0) * (x1 - x0) / (y1 - y0))
        if len(crossings) < 2:
            continue
        left, right = max(0.0, min(crossings)), min(float(size), max(crossings))
        row = sub_row // SUB_ROWS
        for x in range(int(left), min(size, int(right) + 1)):
            share = min(right, x + 1.0) - max(left, float(x))
            if share > 0:
                cover[(x, row)] = cover.get((x, row), 0.0) + share / SUB_ROWS
    return cover


def rasterise(view_size, polygons, size):
    """RGBA bytes, row by row, of the polygons drawn over a transparent square of `size`."""
    scale = size / view_size
    pixels = [[0.0, 0.0, 0.0, 0.0] for _ in range(size * size)]  # premultiplied
    for points, rgb, opacity in polygons:
        scaled = [(x * scale, y * scale) for x, y in points]
        for (x, y), share in coverage(scaled, size).items():
            a = min(1.0, share) * opacity
            p = pixels[y * size + x]
            for c in range(3):
                p[c] = rgb[c] * a + p[c] * (1.0 - a)
            p[3] = a + p[3] * (1.0 - a)
    out = bytearray()
    for p in pixels:
        alpha = p[3]
        colour = [p[c] / alpha if alpha > 0 else 0.0 for c in range(3)]
        out += bytes(min(255, max(0, round(v * 255))) for v in colour + [alpha])
    return bytes(out)


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def png_stream(rgba, size):
    """The zlib stream of a PNG's IDAT: every row with filter type 0."""
    stride = size * 4
    return b"".join(b"\0" + rgba[y * stride : (y + 1) * stride] for y in range(size))


def png_bytes(rgba, size):
    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    data = zlib.compress(png_stream(rgba, size), 9)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", data) + chunk(b"IEND", b"")


def idat_stream(path):
    """The inflated IDAT data of a PNG file (compared instead of bytes: zlib versions differ)."""
    data = path.read_bytes()
    at, packed = 8, []
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at : at + 8])
        if kind == b"IDAT":
            packed.append(data[at + 8 : at + 8 + length])
        at += length + 12
    return zlib.decompress(b"".join(packed))


def main(argv):
    check = argv[1:] == ["--check"]
    if argv[1:] and not check:
        sys.exit("usage: make-icons.py [--check]")
    svg = ICONS / "scalable" / "apps" / f"{APP_ID}.svg"
    view_size, polygons = read_svg(svg)
    stale = []
    for size in SIZES:
        rgba = rasterise(view_size, polygons, size)
        path = ICONS / f"{size}x{size}" / "apps" / f"{APP_ID}.png"
        if check:
            if not path.exists() or idat_stream(path) != png_stream(rgba, size):
                stale.append(str(path.relative_to(ROOT)))
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(png_bytes(rgba, size))
        print(f"wrote {path.relative_to(ROOT)}")
    if stale:
        print("icons differ from their SVG (run scripts/make-icons.py):", *stale, sep="\n  ")
        return 1
    if check:
        print(f"icons: {len(SIZES)} PNG sizes match {svg.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
