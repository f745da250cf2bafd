#!/usr/bin/env python3
"""The scan figures of docs/performance.md: writes two scans the way the world makes them and
times `glissade scan` on each (wall time and peak memory, by /usr/bin/time).

  tests/engine/scan/scan_figures.py GLISSADE_BINARY WORK_DIR

- room.xyz: a room's LiDAR cloud in metres, 100,000 points (a 6 x 5 m floor, four walls 2.5 m
  high, a table and a cabinet, 3 mm of noise, 0.2 % stray points in the air), seeded;
- bumpy-torus.stl: a scanned object of 500,000 triangles as binary STL (a triangle soup, as
  scanners' and CAD tools' exports are), 0.4 m across, with bumps of 5 mm.
"""
import math
import random
import struct
import subprocess
import sys
import time
from pathlib import Path


def room_cloud(count, seed):
    rng = random.Random(seed)
    faces = [((0, 0, 0), (6, 0, 0), (0, 5, 0)),
             ((0, 0, 0), (0, 5, 0), (0, 0, 2.5)), ((6, 0, 0), (0, 0, 2.5), (0, 5, 0)),
             ((0, 0, 0), (0, 0, 2.5), (6, 0, 0)), ((0, 5, 0), (6, 0, 0), (0, 0, 2.5)),
             ((2, 1.5, 0.75), (1.2, 0, 0), (0, 0.8, 0))]
    for lx, ly in ((2.05, 1.55), (3.1, 1.55), (2.05, 2.2), (3.1, 2.2)):
        faces.append(((lx, ly, 0), (0.05, 0, 0), (0, 0, 0.75)))
        faces.append(((lx, ly + 0.05, 0), (0, 0, 0.75), (0.05, 0, 0)))
    cx, cy = 4.8, 4.2
    faces += [((cx, cy, 0), (0.5, 0, 0), (0, 0, 1.8)), ((cx, cy, 0), (0, 0, 1.8), (0, 0.4, 0)),
              ((cx + 0.5, cy, 0), (0, 0.4, 0), (0, 0, 1.8)), ((cx, cy, 1.8), (0.5, 0, 0), (0, 0.4, 0))]

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    def norm(a):
        return math.sqrt(sum(x * x for x in a))

    area = sum(norm(cross(a, b)) for _, a, b in faces)
    points = []
    for o, a, b in faces:
        n = cross(a, b)
        n = tuple(x / norm(n) for x in n)
        for _ in range(round(0.998 * count * norm(cross(a, b)) / area)):
            u, v, w = rng.random(), rng.random(), rng.gauss(0.0, 0.003)
            points.append(tuple(o[k] + u * a[k] + v * b[k] + w * n[k] for k in range(3)))
    for _ in range(count // 500):
        points.append((rng.uniform(0.5, 5.5), rng.uniform(0.5, 4.5), rng.uniform(0.2, 2.3)))
    return points


def bumpy_torus_stl(path, n, m):
    """A torus of n x m quads (2 n m triangles) with 5 mm bumps, as binary STL."""
    def vertex(i, j):
        u, v = 2 * math.pi * i / n, 2 * math.pi * j / m
        r = 0.05 + 0.005 * math.sin(7 * u) * math.sin(5 * v)
        rho = 0.15 + r * math.cos(v)
        return (rho * math.cos(u), rho * math.sin(u), r * math.sin(v))

    grid = [[vertex(i, j) for j in range(m)] for i in range(n)]
    with open(path, "wb") as out:
        out.write(b"glissade scan_figures.py".ljust(80, b"\0"))
        out.write(struct.pack("<I", 2 * n * m))
        for i in range(n):
            for j in range(m):
                a, b = grid[i][j], grid[(i + 1) % n][j]
                c, d = grid[(i + 1) % n][(j + 1) % m], grid[i][(j + 1) % m]
                for tri in ((a, b, c), (a, c, d)):
                    out.write(struct.pack("<3f", 0, 0, 0))
                    for p in tri:
                        out.write(struct.pack("<3f", *p))
                    out.write(b"\0\0")


def timed(command):
    start = time.monotonic()
    run = subprocess.run(["/usr/bin/time", "-f", "%M"] + command, capture_output=True, text=True)
    seconds = time.monotonic() - start
    if run.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({run.returncode}):\n{run.stderr}")
    peak_kib = int(run.stderr.strip().splitlines()[-1])
    return seconds, peak_kib / 1024.0, run.stdout


def main():
    binary, work = sys.argv[1], Path(sys.argv[2])
    work.mkdir(parents=True, exist_ok=True)
    room = work / "room.xyz"
    room.write_text("".join("%.6f %.6f %.6f\n" % p for p in room_cloud(100000, 7)))
    torus = work / "bumpy-torus.stl"
    bumpy_torus_stl(torus, 500, 500)
    for name, scan in (("room cloud, 100,000 points", room), ("bumpy torus, 500,000 triangles", torus)):
        seconds, mib, report = timed([binary, "scan", str(scan), "--replace-obstacles", "--quiet",
                                      "--out", str(work / (scan.stem + ".yaml"))])
        print(f"== {name}: {seconds:.1f} s, peak {mib:.0f} MiB")
        print(report)


if __name__ == "__main__":
    main()
