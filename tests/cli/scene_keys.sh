#!/usr/bin/env bash
# The scene keys of issue #17 item 5: contact_model = "none" (a bonds-only lattice) with
# platens of their own stiffness (platen_kn) held still first (hold_steps); a free run
# with a wall of its own stiffness (kn) records the wall's force in its history; fixed
# discs given a velocity (fixed_vx) move with it exactly; the neighbour skin as a key.
set -euo pipefail
bin=$1 py=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
# A hexagonal lattice of equal touching 1 mm discs, 6 across and 7 rows; one extra fixed
# disc far to the side for the fixed-velocity check.
"$py" - "$d" <<'PY'
import sys, math
d = sys.argv[1]
r = 1e-3
with open(d + "/lattice.csv", "w") as f:
    f.write("x,y,radius,fixed\n")
    for row in range(7):
        for col in range(6):
            f.write("%.12g,%.12g,%g,0\n" % (2 * r * col + (r if row % 2 else 0), row * math.sqrt(3) * r, r))
with open(d + "/free.csv", "w") as f:
    f.write("x,y,radius,fixed\n0,0.001,1e-3,0\n0.05,0.05,1e-3,1\n")
PY
cat > "$d/lattice.toml" <<T
[material]
contact_model = "none"
[specimen]
shape = "file"
packing_file = "$d/lattice.csv"
[bonds]
mode = "all"
gap = "1 um"
[test]
kind = "ucs"
platen_velocity = 0.05
platen_kn = 1e10
hold_steps = 2000
strain_limit = 0.002
[run]
skin = "0.05 mm"
T
cat > "$d/free.toml" <<T
[material]
contact_model = "none"
[specimen]
shape = "file"
packing_file = "$d/free.csv"
fixed_vx = 0.5
[bonds]
mode = "none"
[[walls]]
name = "floor"
x0 = -0.01
y0 = 0
x1 = 0.01
y1 = 0
kn = 1e8
[test]
kind = "none"
[run]
steps = 1000
gravity_y = -9.81
T
"$bin" check "$d/lattice.toml"
"$bin" run "$d/lattice.toml" --out "$d/lattice" --quiet --no-pictures
"$bin" run "$d/free.toml" --out "$d/free" --quiet --no-pictures
"$py" - "$d" <<'PY'
import json, sys
import h5py, numpy as np
d = sys.argv[1]
s = json.load(open(d + "/lattice/summary.json"))
assert s["status"] == "completed" and s["youngs_modulus_pa"] > 0, s
with h5py.File(d + "/lattice/run.h5", "r") as f:
    step = f["history/step"][:]
    assert step[0] == 2000, step[:3]  # the test starts after the platens' hold
    walls = f["frames/%06d/walls" % 1]
    assert sorted(walls["name"].asstr()[:]) == ["platen_bottom", "platen_top"]
    # Every touching pair of the lattice is bonded: 7 rows of 5 horizontal pairs and 6 row
    # gaps of 11 diagonal pairs.
    assert len(f["bonds/id_a"]) == 7 * 5 + 6 * 11, len(f["bonds/id_a"])
    skin = f["parameters"].attrs["scene"]
    assert "skin" in (skin.decode() if isinstance(skin, bytes) else skin)
with h5py.File(d + "/free/run.h5", "r") as f:
    fy = f["history/wall_floor_fy"][:]
    assert f["history/wall_floor_fy"].attrs["units"] == "N"
    # The disc sits on the floor: after settling the wall carries its weight m g.
    m = 3000 * np.pi * 1e-6
    assert abs(abs(fy[-1]) - m * 9.81) < 0.05 * m * 9.81, (fy[-1], m * 9.81)
    last = f["frames"][sorted(f["frames"].keys())[-1]]
    first = f["frames/000000"]
    moved = last["x"][1] - first["x"][1]
    dt = last.attrs["time"] - first.attrs["time"]
    assert abs(moved - 0.5 * dt) < 1e-12, (moved, 0.5 * dt)
print("scene keys ok")
PY
