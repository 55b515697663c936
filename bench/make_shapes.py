#!/usr/bin/env python3
"""Writes generated test shapes as OFF, the kinds of mesh a person brings that the shared meshes
lack (docs/benchmarks.md, "Generated and faceted shapes"):
  blob OUT.off        an icosphere split 6 times (81 920 faces), pushed out by smooth bumps and
                      0.2 % Gaussian noise: a scan-like organic surface
  blob-holes OUT.off  the same with three round holes cut in it: an open scan
  knot OUT.off        a (2, 3) torus knot tube, 600 x 30 quads: a smooth swept shape
  gear N H OUT.off    a spur gear's blank of N trapezoid teeth (root radius 1, tip 1.1) and
                      height H, every side facet two triangles, the caps fans
Deterministic (fixed seed). Usage: make_shapes.py KIND [ARGS] OUT.off"""
import math
import random
import sys


def write_off(path, V, F):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for v in V:
            f.write("%.6f %.6f %.6f\n" % tuple(v))
        for t in F:
            f.write("3 %d %d %d\n" % tuple(t))


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def icosphere(splits):
    t = (1 + 5 ** 0.5) / 2
    V = [unit(v) for v in [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                           [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]]
    F = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
         [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    for _ in range(splits):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                V.append(unit([V[a][i] + V[b][i] for i in range(3)]))
                middle[key] = len(V) - 1
            return middle[key]

        G = []
        for a, b, c in F:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            G += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        F = G
    return V, F


def blob():
    V, F = icosphere(6)
    rng = random.Random(7)
    out = []
    for x, y, z in V:
        r = (1 + 0.25 * math.sin(3 * x + 1) * math.cos(2 * y) + 0.15 * math.sin(4 * z + 2 * x) +
             0.3 * math.exp(-((x - 0.7) ** 2 + (y - 0.3) ** 2) * 8))
        out.append([x * r + rng.gauss(0, 0.002), 0.8 * y * r + rng.gauss(0, 0.002),
                    1.3 * z * r + rng.gauss(0, 0.002)])
    return out, F


def blob_holes():
    V, F = blob()
    centres = [V[0], V[len(V) // 3], V[2 * len(V) // 3]]
    keep = [t for t in F if all(
        math.dist([sum(V[i][k] for i in t) / 3 for k in range(3)], p) > 0.12 for p in centres)]
    used = sorted({i for t in keep for i in t})
    index = {v: i for i, v in enumerate(used)}
    return [V[i] for i in used], [[index[i] for i in t] for t in keep]


def knot():
    N, M, r = 600, 30, 0.18

    def curve(s):
        return ((2 + math.cos(3 * s)) * math.cos(2 * s), (2 + math.cos(3 * s)) * math.sin(2 * s),
                math.sin(3 * s))

    V, F = [], []
    for i in range(N):
        s = 2 * math.pi * i / N
        p, q = curve(s), curve(s + 1e-4)
        T = unit([q[k] - p[k] for k in range(3)])
        B = unit([T[1], -T[0], 0.0])  # T x (0, 0, 1)
        Nn = [B[1] * T[2] - B[2] * T[1], B[2] * T[0] - B[0] * T[2], B[0] * T[1] - B[1] * T[0]]
        for j in range(M):
            a = 2 * math.pi * j / M
            V.append([p[k] + r * (math.cos(a) * Nn[k] + math.sin(a) * B[k]) for k in range(3)])
    for i in range(N):
        for j in range(M):
            a, b = i * M + j, ((i + 1) % N) * M + j
            c, d = ((i + 1) % N) * M + (j + 1) % M, i * M + (j + 1) % M
            F += [[a, b, c], [a, c, d]]
    return V, F


def gear(teeth, h):
    ring = []
    for i in range(teeth):
        for r, t in [(1.0, 0.0), (1.1, 0.3), (1.1, 0.5), (1.0, 0.8)]:
            a = 2 * math.pi * (i + t) / teeth
            ring.append((r * math.cos(a), r * math.sin(a)))
    n = len(ring)
    V = [[x, y, z] for z in (0.0, h) for x, y in ring] + [[0, 0, 0], [0, 0, h]]
    F = []
    for i in range(n):
        j = (i + 1) % n
        F += [[i, j, n + j], [i, n + j, n + i], [2 * n, j, i], [2 * n + 1, n + i, n + j]]
    return V, F


kind = sys.argv[1] if len(sys.argv) > 1 else ""
if kind == "blob" and len(sys.argv) == 3:
    write_off(sys.argv[2], *blob())
elif kind == "blob-holes" and len(sys.argv) == 3:
    write_off(sys.argv[2], *blob_holes())
elif kind == "knot" and len(sys.argv) == 3:
    write_off(sys.argv[2], *knot())
elif kind == "gear" and len(sys.argv) == 5:
    write_off(sys.argv[4], *gear(int(sys.argv[2]), float(sys.argv[3])))
else:
    sys.exit(__doc__)
