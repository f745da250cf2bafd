#!/usr/bin/env python3
"""The scan figures of docs/performance.md: writes scans the way the world makes them and
times `glissade scan` on each (wall time and peak memory, by /usr/bin/time).

  tests/engine/scan/scan_figures.py GLISSADE_BINARY WORK_DIR

- room.xyz: a room's LiDAR cloud in metres, 100,000 points (a 6 x 5 m floor, four walls 2.5 m
  high, a table and a cabinet, 3 mm of noise, 0.2 % stray points in the air), seeded;
- cad-room-N.xyz: the same room sampled from its CAD model, 60,000 points exactly on its planes,
  no noise and no strays, three seeds;
- cad-room-mesh-{inward,outward}.stl: the room's CAD model as binary STL, two triangles per
  rectangle, its normals into the room or out of it (the room drawn as a solid box);
- scanned-room-mesh.stl: the room as a scanner's mesh, 5 cm triangles with 3 mm of noise, its
  normals out of the room;
- phone-room.ply: the room as a phone's scanner app writes it: binary PLY, 2.5 cm triangles with
  2 mm of noise, welded, with colours, Y up, 3 % of the triangles missing;
- bumpy-torus.stl: a scanned object of 500,000 triangles as binary STL (a triangle soup, as
  scanners' and CAD tools' exports are), 0.4 m across, with bumps of 5 mm.

For each room, the share of its air that the obstacles cover: 20,000 seeded points at least
0.3 m from every surface of the room, each tested against every part's hull grown by its margin
(scipy's hull facets, offset by the margin: an outer bound of the obstacle).
"""
import math
import random
import struct
import subprocess
import sys
import time
from pathlib import Path


def room_faces():
    """The room's rectangles (origin, a, b), as tests/engine/scan/scan_fixtures.h has them: a x b
    points into the room's air for the floor and the walls."""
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
    return faces


def room_cloud(count, seed, noise=0.003, strays=True):
    rng = random.Random(seed)
    faces = room_faces()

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
            u, v, w = rng.random(), rng.random(), rng.gauss(0.0, noise) if noise else 0.0
            points.append(tuple(o[k] + u * a[k] + v * b[k] + w * n[k] for k in range(3)))
    for _ in range(count // 500 if strays else 0):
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


def write_stl(path, triangles):
    """Triangles (three corners each) as binary STL, a soup."""
    with open(path, "wb") as out:
        out.write(b"glissade scan_figures.py".ljust(80, b"\0"))
        out.write(struct.pack("<I", len(triangles)))
        for tri in triangles:
            out.write(struct.pack("<3f", 0, 0, 0))
            for p in tri:
                out.write(struct.pack("<3f", *p))
            out.write(b"\0\0")


def room_mesh(step, noise, seed, outward):
    """The room's rectangles as triangles: two each (its CAD model) with step 0, else a grid of
    `step` with `noise` along each face's normal at every vertex (a scanner's mesh); with
    `outward`, wound so that the normals point out of the room (the room drawn as a solid)."""
    rng = random.Random(seed)
    triangles = []
    for o, a, b in room_faces():
        na = max(1, round(math.hypot(*a) / step)) if step else 1
        nb = max(1, round(math.hypot(*b) / step)) if step else 1
        n = (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
        n = tuple(x / math.hypot(*n) for x in n)
        grid = {}
        for i in range(na + 1):
            for j in range(nb + 1):
                w = rng.gauss(0.0, noise) if noise else 0.0
                grid[i, j] = tuple(o[k] + a[k] * i / na + b[k] * j / nb + w * n[k] for k in range(3))
        for i in range(na):
            for j in range(nb):
                p, q, r, t = grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]
                for tri in ((p, q, r), (p, r, t)):
                    triangles.append((tri[0], tri[2], tri[1]) if outward else tri)
    return triangles


def write_phone_ply(path, triangles, seed):
    """Triangles as a phone scanner's binary PLY: welded vertices with colours, Y up, 3 % of the
    triangles left out (holes)."""
    rng = random.Random(seed)
    index, vertices, faces = {}, [], []
    for tri in triangles:
        if rng.random() < 0.03:
            continue
        face = []
        for p in tri:
            key = tuple(round(c, 6) for c in p)
            if key not in index:
                index[key] = len(vertices)
                vertices.append(key)
            face.append(index[key])
        faces.append(face)
    with open(path, "wb") as out:
        out.write(("ply\nformat binary_little_endian 1.0\ncomment scan_figures.py\nelement vertex %d\n"
                   "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                   "property uchar green\nproperty uchar blue\nelement face %d\n"
                   "property list uchar uint vertex_indices\nend_header\n" % (len(vertices), len(faces))).encode())
        for x, y, z in vertices:
            out.write(struct.pack("<3f3B", x, z, -y, 128, 128, 128))  # Y up
        for a, b, c in faces:
            out.write(struct.pack("<B3I", 3, a, b, c))


def air_points(count, seed):
    """Points of the room's air at least 0.3 m from the floor, the walls, the table and the cabinet."""
    rng = random.Random(seed)
    points = []
    while len(points) < count:
        p = (rng.uniform(0.3, 5.7), rng.uniform(0.3, 4.7), rng.uniform(0.3, 2.2))
        near_table = 1.7 < p[0] < 3.5 and 1.2 < p[1] < 2.6 and p[2] < 1.05
        near_cabinet = p[0] > 4.5 and p[1] > 3.9 and p[2] < 2.1
        if not near_table and not near_cabinet:
            points.append(p)
    return points


def covered_air(scene_path, air):
    """The fraction of `air` inside some scan part (hull facets moved out by the margin)."""
    import numpy
    from scipy.spatial import ConvexHull
    parts, points, margin = [], None, 0.0
    for line in Path(scene_path).read_text().splitlines():
        text = line.strip()
        if text.startswith("- name: scan_"):
            points = []
        elif points is not None and text.startswith("- ["):
            points.append([float(x) for x in text[3:-1].split(",")])
        elif points is not None and text.startswith("margin:"):
            margin = float(text.split(":")[1])
            parts.append((ConvexHull(numpy.array(points)).equations, margin))
            points = None
    air = numpy.array(air)
    inside = numpy.zeros(len(air), dtype=bool)
    for equations, margin in parts:
        inside |= numpy.all(air @ equations[:, :3].T + equations[:, 3] <= margin, axis=1)
    return inside.mean(), len(parts)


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
    scans = [("room cloud, 100,000 points", room, True, [])]
    for seed in (1, 2, 3):
        cad = work / f"cad-room-{seed}.xyz"
        cad.write_text("".join("%.6f %.6f %.6f\n" % p for p in room_cloud(60000, seed, 0.0, False)))
        scans.append((f"CAD room cloud, 60,000 points, seed {seed}", cad, True, []))
    for outward in (False, True):
        cad = work / ("cad-room-mesh-%s.stl" % ("outward" if outward else "inward"))
        write_stl(cad, room_mesh(0, 0.0, 1, outward))
        scans.append(("room CAD mesh, 36 triangles, normals %s" % ("out of the room" if outward else "into it"), cad, True, []))
    scanned = work / "scanned-room-mesh.stl"
    write_stl(scanned, room_mesh(0.05, 0.003, 2, True))
    scans.append(("scanned room mesh, 5 cm triangles, 3 mm noise, normals out of the room", scanned, True, []))
    phone = work / "phone-room.ply"
    write_phone_ply(phone, room_mesh(0.025, 0.002, 9, False), 4)
    scans.append(("phone's room scan, binary PLY, 2.5 cm triangles, Y up, 3 % holes", phone, True, ["--up", "y"]))
    torus = work / "bumpy-torus.stl"
    bumpy_torus_stl(torus, 500, 500)
    scans.append(("bumpy torus, 500,000 triangles", torus, False, []))
    air = air_points(20000, 1)
    for name, scan, is_room, options in scans:
        out = work / (scan.stem + ".yaml")
        seconds, mib, report = timed([binary, "scan", str(scan)] + options + ["--replace-obstacles", "--quiet",
                                      "--out", str(out)])
        print(f"== {name}: {seconds:.1f} s, peak {mib:.0f} MiB")
        if is_room:
            fraction, parts = covered_air(out, air)
            print(f"   air covered by its {parts} parts: {100 * fraction:.1f} %")
        print(report)


if __name__ == "__main__":
    main()
