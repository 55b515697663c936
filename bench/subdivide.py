#!/usr/bin/env python3
"""Splits every triangle of a mesh 1 -> 4 at its edge midpoints LEVELS times (the same surface,
4^LEVELS as many faces) and writes a binary STL: a real mesh at scan size for scripts/bench.
With NOISE, every vertex after the split moves by Gaussian noise of that standard deviation
(relative to the bounding-box diagonal; seeded, so the file is the same every time), as the
vertices of a raw scan scatter about its surface. Reads OFF, OBJ (faces fanned into
triangles) or STL. Usage: subdivide.py IN LEVELS OUT.stl [NOISE]"""
import math, random, struct, sys


def read_off(path):
    lines = [l for l in open(path).read().split("\n") if l.strip() and not l.startswith("#")]
    nv, nf = map(int, lines[1].split()[:2])
    V = [tuple(map(float, l.split()[:3])) for l in lines[2:2 + nv]]
    F = []
    for l in lines[2 + nv:2 + nv + nf]:
        idx = list(map(int, l.split()))[1:]
        F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
    return V, F


def read_obj(path):
    V, F = [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            V.append(tuple(map(float, t[1:4])))
        elif t[0] == "f":
            idx = [int(x.split("/")[0]) - 1 for x in t[1:]]
            F += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
    return V, F


def read_stl(path):
    """ASCII or binary STL, its corners welded where they are the same point."""
    data = open(path, "rb").read()
    corners = []
    if data[:5] == b"solid" and b"facet" in data[:512]:
        corners = [tuple(map(float, l.split()[1:4])) for l in data.decode().splitlines()
                   if l.strip().startswith("vertex")]
    else:
        count = struct.unpack_from("<I", data, 80)[0]
        for i in range(count):
            f = struct.unpack_from("<12f", data, 84 + 50 * i)
            corners += [f[3:6], f[6:9], f[9:12]]
    index, V = {}, []
    for p in corners:
        if p not in index:
            index[p] = len(V)
            V.append(p)
    ids = [index[p] for p in corners]
    return V, [tuple(ids[i:i + 3]) for i in range(0, len(ids), 3)]


src, levels, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
noise = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
ext = src.lower().rsplit(".", 1)[-1]
V, F = {"obj": read_obj, "stl": read_stl}.get(ext, read_off)(src)
for _ in range(levels):
    mid = {}

    def midpoint(a, b):
        key = (a, b) if a < b else (b, a)
        i = mid.get(key)
        if i is None:
            i = mid[key] = len(V)
            V.append(tuple(0.5 * (V[a][j] + V[b][j]) for j in range(3)))
        return i

    G = []
    for a, b, c in F:
        x, y, z = midpoint(a, b), midpoint(b, c), midpoint(c, a)
        G += [(a, x, z), (x, b, y), (z, y, c), (x, y, z)]
    F = G
if noise > 0:
    lo = [min(v[k] for v in V) for k in range(3)]
    hi = [max(v[k] for v in V) for k in range(3)]
    sigma = noise * math.dist(lo, hi)
    rng = random.Random(11)
    V = [tuple(c + rng.gauss(0, sigma) for c in v) for v in V]
record = struct.Struct("<12fH")
data = bytearray(b"\0" * 80) + struct.pack("<I", len(F))
for a, b, c in F:
    p, q, r = V[a], V[b], V[c]
    u = [q[i] - p[i] for i in range(3)]
    w = [r[i] - p[i] for i in range(3)]
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
    length = (n[0] ** 2 + n[1] ** 2 + n[2] ** 2) ** 0.5 or 1.0
    data += record.pack(n[0] / length, n[1] / length, n[2] / length, *p, *q, *r, 0)
open(out, "wb").write(data)
