#!/usr/bin/env python3
"""LAMMPS data file of the bpm2d bench's contacts lattice (bench/bench_cases.cpp):
a triangular lattice of spacing a = 2 R_mean, R_mean = 0.27 mm (1 + 1.56) / 2, over
54 x 108 mm, radii 0.5 a (1 + 0.01 u), Table-1 density 3000 kg/m3 as a disc of unit
thickness (LAMMPS: mass = rho pi r^2 with `set density/disc`)."""
import math
import sys

rmean = 0.27e-3 * (1 + 1.56) / 2
a = 2 * rmean
row = a * math.sqrt(3) / 2
nx, ny = int(0.054 / a), int(0.108 / row)
state = 7
atoms = []
for j in range(ny):
    for i in range(nx):
        state = (1103515245 * state + 12345) % 2**31
        u = state / 2**31
        r = 0.5 * a * (1 + 0.01 * u)
        atoms.append((a * (i + 0.5 * (j % 2)) + rmean, row * j + rmean, 2 * r))
w, h = nx * a + a, (ny - 1) * row + 2 * rmean
with open(sys.argv[1], "w") as f:
    f.write("bpm2d bench lattice\n\n%d atoms\n1 atom types\n\n" % len(atoms))
    f.write("%r %r xlo xhi\n%r %r ylo yhi\n-0.001 0.001 zlo zhi\n\nAtoms # sphere\n\n" % (-0.5 * a, w, 0.0, h))
    for k, (x, y, d) in enumerate(atoms, 1):
        f.write("%d 1 %r 3000 %r %r 0\n" % (k, d, x, y))
# The four walls at the box edges, for in.granular2d to include.
with open(sys.argv[1].rsplit("/", 1)[0] + "/walls.in" if "/" in sys.argv[1] else "walls.in", "w") as f:
    f.write("fix wx all wall/gran hooke/history 12e9 7.06e9 0 0 0 0 xplane %r %r\n" % (-0.5 * a, w))
    f.write("fix wy all wall/gran hooke/history 12e9 7.06e9 0 0 0 0 yplane %r %r\n" % (0.0, h))
