#!/usr/bin/env bash
# The lab shortcuts' material file and test settings (issue #17 item 4): the Table-1 file
# gives the default run bit for bit, a weaker file a lower peak, bad files exit 2, and the
# settings reach the scene stored in run.h5.
set -uo pipefail
bin=$(realpath "$1") py=$2 src=$(realpath "$3/..")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
small="--width 6 --height 12 --seed 2 --threads 1 --quiet --no-pictures"
"$bin" ucs $small --out default || fails=$((fails + 1))
"$bin" ucs $small --material "$src/specimens/materials/table1_concrete.toml" --out table1 || fails=$((fails + 1))
sed 's/"50 MPa"/"25 MPa"/g' "$src/specimens/materials/table1_concrete.toml" > weak.toml
"$bin" ucs $small --material weak.toml --stop-fraction 0.5 --strain-limit 0.04 --history-every 50 --out weak \
  || fails=$((fails + 1))
"$py" - <<'PY' || fails=$((fails + 1))
import json, h5py
d, t, w = (json.load(open(n + "/summary.json")) for n in ("default", "table1", "weak"))
assert d["peak_stress_pa"] == t["peak_stress_pa"], (d["peak_stress_pa"], t["peak_stress_pa"])
assert w["peak_stress_pa"] < 0.7 * d["peak_stress_pa"], (w["peak_stress_pa"], d["peak_stress_pa"])
scene = h5py.File("weak/run.h5", "r")["parameters"].attrs["scene"]
scene = scene.decode() if isinstance(scene, bytes) else scene
for text in ("pb_tensile_mean = '25 MPa'", "stop_fraction = 0.5", "strain_limit = 0.04", "history_every = 50"):
    assert text in scene, text
print("material file: Table 1 bit for bit (%.8g Pa), weak %.4g Pa; settings in the scene" %
      (d["peak_stress_pa"], w["peak_stress_pa"]))
PY
printf '[material]\ndensity = 2500\n[specimen]\nshape = "disc"\n' > two_tables.toml
msg=$("$bin" ucs $small --material two_tables.toml --out x 2>&1); rc=$?
[[ $rc -eq 2 ]] && grep -q "must hold one \[material\] table" <<<"$msg" || { echo "FAIL two tables: $rc $msg"; fails=$((fails + 1)); }
printf '[material]\ndensty = 2500\n' > typo.toml
msg=$("$bin" ucs $small --material typo.toml --out x 2>&1); rc=$?
[[ $rc -eq 2 ]] && grep -q "densty: unknown key" <<<"$msg" || { echo "FAIL typo: $rc $msg"; fails=$((fails + 1)); }
# Issue #17 item 3: the picture script is found relative to the binary, so a moved tree
# (bin/ and share/bpm2d/ side by side) still makes its pictures.
mkdir -p moved/bin moved/share && cp "$bin" moved/bin/ && cp -r "$(dirname "$bin")/../share/bpm2d" moved/share/
env -u BPM2D_DATA_DIR moved/bin/bpm2d ucs --width 3 --height 6 --quiet --out moved_run >/dev/null 2>&1
[[ -s moved_run/stress_strain.png && -s moved_run/failure_pattern.png ]] || { echo "FAIL moved tree: no pictures"; fails=$((fails + 1)); }
# Issue #15 item 4: bonds broken in genesis are not the test's cracks. With 0.02 MPa
# bonds (a fifth of genesis's isotropic stress) the release from the vessel breaks most
# of them; the summary's crack counts are the test's own (they equal n_bonds_broken), and
# run.h5 keeps every break, genesis's included.
sed -e 's/50 MPa/0.02 MPa/g' -e 's/"5 MPa"/"0.002 MPa"/g' "$src/specimens/materials/table1_concrete.toml" > weak_bonds.toml
"$bin" ucs --width 6 --height 12 --material weak_bonds.toml --quiet --no-pictures --out genesis_cracks >/dev/null 2>&1
"$py" - genesis_cracks <<'PY' || { echo "FAIL genesis cracks counted"; fails=$((fails + 1)); }
import json, sys, h5py
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
with h5py.File(d + "/run.h5", "r") as f:
    start = f["history/step"][0]
    steps = f["cracks/step"][:]
genesis = int((steps <= start).sum())
assert genesis > 10, genesis
assert s["cracks_tensile"] + s["cracks_shear"] == s["n_bonds_broken"] == len(steps) - genesis, (s, genesis)
PY
# Issue #14 item 2: the biaxial test in a periodic cell, from the flags and from the
# example scene: a periodic summary, the cell's stresses, its pictures; a periodic cell
# with a platen test or walls is refused before anything is built.
"$bin" biaxial --periodic --width 6 --height 6 --confining-stress 1 --threads 1 --quiet --out periodic >/dev/null 2>&1 \
  || { echo "FAIL periodic biaxial"; fails=$((fails + 1)); }
"$py" - periodic <<'PY' || { echo "FAIL periodic summary"; fails=$((fails + 1)); }
import json, sys, h5py
s = json.load(open(sys.argv[1] + "/summary.json"))
assert s["status"] == "completed" and s["periodic"] == 1, s
assert s["peak_deviatoric_stress_pa"] > 0 and s["cell_width_m"] > 0.005
with h5py.File(sys.argv[1] + "/run.h5", "r") as f:
    h = f["history"]
    assert "cell_shear_stress" in h and "force_left" not in h
    # The servo holds sigma_3 (bond-break bursts in a cell this small kick it for a sample
    # or two: the median, and every sample before the first crack).
    s3, cracks = h["confining_stress"][:], h["cracks_tensile"][:] + h["cracks_shear"][:]
    import numpy as np
    assert abs(np.median(s3) / 1e6 - 1) < 0.005, np.median(s3)
    assert np.all(np.abs(s3[cracks == 0] / 1e6 - 1) < 0.005)
PY
[[ -s periodic/stress_strain.png && -s periodic/failure_pattern.png ]] || { echo "FAIL periodic pictures"; fails=$((fails + 1)); }
printf '[specimen]\nshape = "periodic_cell"\nwidth = "6 mm"\nheight = "6 mm"\n[test]\nkind = "ucs"\n' > periodic_ucs.toml
msg=$("$bin" run periodic_ucs.toml --out x 2>&1); rc=$?
[[ $rc -eq 2 && ! -e x ]] && grep -q 'takes \[test\] kind = "biaxial"' <<<"$msg" || { echo "FAIL periodic ucs: $rc $msg"; fails=$((fails + 1)); }
# A --material file whose name holds a newline and TOML (issue #33): the name goes into a
# comment of the generated scene and must not become a table of it (a second [run] there
# made the scene unreadable: exit 2).
evil=$'mat\n[run]\nthreads = 999\n#.toml'
printf '[material]\npb_tensile_mean = "40 MPa"\n' > "$evil"
msg=$("$bin" ucs --width 3 --height 6 --material "$evil" --no-pictures --quiet --out inj --overwrite 2>&1); rc=$?
[[ $rc -eq 0 ]] || { echo "FAIL --material name injection: $rc $msg"; fails=$((fails + 1)); }
echo "$fails failed"
[[ $fails -eq 0 ]]
