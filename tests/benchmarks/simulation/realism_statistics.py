#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 pcl_terrain contributors
# SPDX-License-Identifier: BSD-3-Clause
"""Per-class cell statistics of simulated and real grids (docs/simulation.md, "Realism, measured").

Reads the `*.cells.csv` of `pcl_terrain grid` runs, keeps classifiable ground cells with a ground
truth, normalises each data set's intensities by the median cell mean intensity of its first listed
(road-like) class,
prints a Markdown table and draws histogram PNGs (standard library only: zlib + struct).

Usage: realism_statistics.py OUT_PREFIX NAME=GRID_DIR:reference_class,class,… …
"""
import csv
import glob
import os
import struct
import sys
import zlib

COLOURS = {"asphalt": (110, 110, 110), "road": (110, 110, 110), "concrete": (110, 110, 110),
           "cobblestones": (40, 80, 220), "sidewalk": (40, 80, 220),
           "grass": (30, 170, 40), "vegetation": (30, 170, 40), "terrain": (150, 200, 60),
           "gravel": (220, 190, 20), "mud": (220, 190, 20), "tiles": (240, 120, 40)}


def read_cells(directory, classes):
    cells = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.cells.csv"))):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                truth = row["ground_truth"]
                if row["classifiable"] != "1" or not truth or (classes and truth not in classes):
                    continue
                cells.setdefault(truth, []).append((float(row["i_mean"]), float(row["h_sigma"])))
    return cells


def quantile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(q * (len(s) - 1) + 0.5))]


def png(path, width, height, pixels):
    raw = b"".join(b"\x00" + bytes(pixels[y * width * 3:(y + 1) * width * 3]) for y in range(height))
    chunk = lambda tag, data: struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def histogram_panels(path, datasets, index, upper, bins=40):
    """One panel per data set (stacked), one step curve per class, x from 0 to `upper`."""
    width, panel = 640, 160
    height = panel * len(datasets)
    pixels = bytearray([255] * (width * height * 3))

    def put(x, y, colour):
        if 0 <= x < width and 0 <= y < height:
            pixels[(y * width + x) * 3:(y * width + x) * 3 + 3] = bytes(colour)

    for p, (name, cells) in enumerate(datasets):
        top = p * panel
        for x in range(width):
            put(x, top + panel - 1, (0, 0, 0))
        for k in range(0, 5):  # ticks at 0, ¼, ½, ¾ of the range
            for y in range(top + panel - 8, top + panel):
                put(int(k * (width - 1) / 4), y, (0, 0, 0))
        for cls, values in cells.items():
            counts = [0] * bins
            for v in values:
                counts[min(bins - 1, max(0, int(v[index] / upper * bins)))] += 1
            peak = max(counts) or 1
            colour = COLOURS.get(cls, (200, 0, 200))
            previous = None
            for b, c in enumerate(counts):
                y = top + panel - 2 - int((panel - 12) * c / peak)
                x0, x1 = int(b * width / bins), int((b + 1) * width / bins)
                for x in range(x0, x1):
                    for t in (0, 1):
                        put(x, y + t, colour)
                if previous is not None:
                    for yy in range(min(previous, y), max(previous, y) + 1):
                        put(x0, yy, colour)
                previous = y
    png(path, width, height, pixels)


def main():
    prefix, specs = sys.argv[1], sys.argv[2:]
    datasets = []
    for spec in specs:
        name, rest = spec.split("=", 1)
        directory, _, classes = rest.partition(":")
        cells = read_cells(directory, set(classes.split(",")) if classes else set())
        # The first listed class (the road-like one) is the reference: its median cell intensity is 1.
        reference = classes.split(",")[0] if classes else min(cells)
        scale = quantile([v[0] for v in cells[reference]], 0.5)
        cells = {c: [(i / scale, h) for i, h in v] for c, v in cells.items()}
        datasets.append((name, cells))
        print(f"| {name} | | | | | median {reference} cell i_mean = {scale:.4g} |")
        for cls in sorted(cells):
            i = [v[0] for v in cells[cls]]
            h = [1000 * v[1] for v in cells[cls]]
            print(f"| | {cls} | {len(i)} | {quantile(i, .5):.2f} ({quantile(i, .25):.2f}–{quantile(i, .75):.2f}) "
                  f"| {quantile(h, .5):.1f} ({quantile(h, .25):.1f}–{quantile(h, .75):.1f}) | |")
    histogram_panels(prefix + "_intensity.png", datasets, 0, 3.0)
    histogram_panels(prefix + "_roughness.png", datasets, 1, 0.06)


if __name__ == "__main__":
    main()
