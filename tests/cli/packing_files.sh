#!/usr/bin/env bash
# Specimens from packing files (CSV and HDF5) and bonds from a file of pairs.
set -euo pipefail
bin=$1 py=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# A 4 x 4 square lattice of touching 1 mm discs; bond the 12 horizontal neighbours.
"$py" - "$dir" <<'PY'
import sys, h5py, numpy as np
d = sys.argv[1]
xs, ys = np.meshgrid(np.arange(4) * 2e-3, np.arange(4) * 2e-3)
x, y = xs.ravel(), ys.ravel()
with open(d + "/pack.csv", "w") as f:
    f.write("x,y,radius\n")
    for a, b in zip(x, y):
        f.write("%.9g,%.9g,1e-3\n" % (a, b))
with open(d + "/bonds.csv", "w") as f:
    for row in range(4):
        for col in range(3):
            f.write("%d,%d\n" % (row * 4 + col, row * 4 + col + 1))
with h5py.File(d + "/pack.h5", "w") as f:
    g = f.create_group("frames/000003")
    g["x"], g["y"], g["radius"] = x, y, np.full(16, 1e-3)
PY
cat > "$dir/csv.toml" <<T
[specimen]
shape = "file"
packing_file = "$dir/pack.csv"
[bonds]
mode = "file"
file = "$dir/bonds.csv"
gap = "1 um"
[test]
kind = "none"
[run]
steps = 200
T
cat > "$dir/h5.toml" <<T
[specimen]
shape = "file"
packing_file = "$dir/pack.h5"
packing_group = "/frames/000003"
[bonds]
mode = "none"
[test]
kind = "none"
[run]
steps = 200
T
"$bin" run "$dir/csv.toml" --out "$dir/csv" --quiet --no-pictures
"$bin" run "$dir/h5.toml" --out "$dir/h5" --quiet --no-pictures
"$py" - "$dir" <<'PY'
import sys, json, h5py
d = sys.argv[1]
with h5py.File(d + "/csv/run.h5", "r") as f:
    state = f["bonds/bond_state"][:]
    assert len(state) == 12 and (state == 1).all(), state
with h5py.File(d + "/h5/run.h5", "r") as f:
    assert "bonds/bond_state" in f and len(f["bonds/bond_state"]) == 0
for case in ("csv", "h5"):
    s = json.load(open("%s/%s/summary.json" % (d, case)))
    assert s["n_particles"] == 16 and s["status"] == "completed", s
print("packing files ok: 16 discs each, 12 bonds from the pairs file")
PY
# A pair of discs too far apart to bond is an input error (exit 2) naming the pair.
echo "0,15" > "$dir/far.csv"
sed "s|$dir/bonds.csv|$dir/far.csv|" "$dir/csv.toml" > "$dir/far.toml"
set +e
msg=$("$bin" run "$dir/far.toml" --out "$dir/far" --quiet 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "bond pair 0, 15" <<<"$msg" || { echo "far pair: rc=$rc $msg"; exit 1; }
echo "far pair refused: $msg"

# Clumps travel in a packing's "clump" column (a run.h5 frame's): two clumps of two
# overlapping discs each, pressed 0.02 mm into each other, and a free disc apart. They
# push apart as rigid bodies: each clump's members stay 1 mm apart, and with equal masses
# and no wall the pair's centre of mass stays where it was (action equals reaction).
"$py" - "$dir" <<'PY'
import sys, h5py, numpy as np
d = sys.argv[1]
with h5py.File(d + "/clumps.h5", "w") as f:
    g = f.create_group("frames/000000")
    g["x"] = np.array([0.0, 1e-3, 2.98e-3, 3.98e-3, 0.0])
    g["y"] = np.array([0.0, 0.0, 0.0, 0.0, 10e-3])
    g["radius"] = np.full(5, 1e-3)
    g["clump"] = np.array([1, 1, 2, 2, 0])
with h5py.File(d + "/lonely.h5", "w") as f:
    g = f.create_group("f")
    g["x"], g["y"], g["radius"], g["clump"] = np.array([0.0, 5e-3]), np.zeros(2), np.full(2, 1e-3), np.array([1, 0])
PY
sed -e "s|$dir/pack.h5|$dir/clumps.h5|" -e "s|/frames/000003|/frames/000000|" "$dir/h5.toml" > "$dir/clumps.toml"
"$bin" run "$dir/clumps.toml" --out "$dir/clumps" --quiet --no-pictures
"$py" - "$dir" <<'PY'
import sys, json, h5py, numpy as np
d = sys.argv[1]
s = json.load(open(d + "/clumps/summary.json"))
assert s["n_particles"] == 5 and s["clumps"] == 2, s
with h5py.File(d + "/clumps/run.h5", "r") as f:
    last = f["frames"][sorted(f["frames"].keys())[-1]]
    x, y, c, i = last["x"][:], last["y"][:], last["clump"][:], last["id"][:]
    x, y, c = x[np.argsort(i)], y[np.argsort(i)], c[np.argsort(i)]
assert c[0] == c[1] != 0 and c[2] == c[3] != 0 and c[0] != c[2] and c[4] == 0, c
for a, b in ((0, 1), (2, 3)):
    assert abs(np.hypot(x[b] - x[a], y[b] - y[a]) - 1e-3) < 1e-12, (a, b, x, y)
gap = (x[2] - x[1]) - 2e-3
assert gap > -0.02e-3 + 1e-9, gap  # they moved apart
com = x[:4].mean()
assert abs(com - (0 + 1e-3 + 2.98e-3 + 3.98e-3) / 4) < 1e-12, com
print("clumps from a packing file ok: 2 rigid clumps, gap %.3g m, centre of mass held" % gap)
PY
sed -e "s|$dir/pack.h5|$dir/lonely.h5|" -e "s|/frames/000003|/f|" "$dir/h5.toml" > "$dir/lonely.toml"
set +e
msg=$("$bin" run "$dir/lonely.toml" --out "$dir/lonely" --quiet 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "clump 1 has one disc" <<<"$msg" && [[ ! -e "$dir/lonely/summary.json" ]] ||
  { echo "lonely clump member: rc=$rc $msg"; exit 1; }
echo "one-disc clump refused: $msg"
