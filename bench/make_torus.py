#!/usr/bin/env python3
"""Writes a torus (R = 1, r = 0.35) with about FACES triangles as OFF: a generated mesh of a
chosen size for scripts/bench. Usage: make_torus.py FACES OUT.off"""
import math, sys

faces, out = int(sys.argv[1]), sys.argv[2]
# faces = 2 n m with m = n / 3 (rings around the tube against segments around the axis).
n = max(6, int(round(math.sqrt(3 * faces / 2))))
m = max(3, int(round(faces / (2 * n))))
R, r = 1.0, 0.35
with open(out, "w") as f:
    f.write("OFF\n%d %d 0\n" % (n * m, 2 * n * m))
    for i in range(n):
        u = 2 * math.pi * i / n
        for j in range(m):
            v = 2 * math.pi * j / m
            f.write("%.9f %.9f %.9f\n" % ((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v)))
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            f.write("3 %d %d %d\n3 %d %d %d\n" % (a, b, c, a, c, d))
