#!/usr/bin/env bash
# bpm2d ucs on a 3 x 6 mm specimen leaves every output, and Debian's h5py reads them.
set -euo pipefail
bin=$1 py=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" ucs --width 3 --height 6 --out "$out" --quiet --vtp --vdb
for f in summary.json run.h5 run.xmf stress_strain.png failure_pattern.png series.pvd run.vdb; do
  [[ -s $out/$f ]] || { echo "missing $f"; exit 1; }
done
ls "$out" | grep -q '\.tmp$' && { echo "temporary files left behind"; exit 1; }
"$py" - "$out" <<'PY'
import json, sys, os
import xml.etree.ElementTree as ET
import h5py
out = sys.argv[1]
s = json.load(open(os.path.join(out, "summary.json")))
for key in ["test", "n_particles", "n_bonds_initial", "n_bonds_broken", "cracks_tensile", "cracks_shear",
            "peak_stress_pa", "strain_at_peak", "youngs_modulus_pa", "poisson_ratio", "steps",
            "simulated_time_s", "wall_time_s", "threads", "particle_steps_per_s", "seed"]:
    assert key in s, key
assert s["status"] == "completed", s["status"]
assert s["peak_stress_pa"] > 0 and s["youngs_modulus_pa"] > 0
# Through a JSON library (issue #17 item 6): integers as integers, switches as booleans,
# shortest round-trip numbers.
text = open(os.path.join(out, "summary.json")).read()
for key in ("n_particles", "steps", "seed", "threads", "n_bonds_initial", "cracks_tensile"):
    assert type(s[key]) is int, key
for key in ("density_scaling", "loading_quasi_static"):
    assert type(s[key]) is bool, key
assert '"timestep_factor": 0.8,' in text, "timestep_factor not written as 0.8"
with h5py.File(os.path.join(out, "run.h5"), "r") as f:
    assert f.attrs["format"] == "bpm2d-run" and f.attrs["units"] == "SI"
    stress = f["history/stress"][:]
    assert len(stress) > 5 and abs(stress.max() - s["peak_stress_pa"]) < 1e-6 * s["peak_stress_pa"]
    frames = sorted(f["frames"].keys())
    assert len(frames) >= 2
    last = f["frames"][frames[-1]]
    assert len(last["x"]) == s["n_particles"] and len(last["radius"]) == s["n_particles"]
    assert len(f["cracks/x"]) == s["n_bonds_broken"]
    scene = f["parameters"].attrs["scene"]
    assert "rectangle" in (scene.decode() if isinstance(scene, bytes) else scene)
    root = ET.parse(os.path.join(out, "run.xmf")).getroot()
    items = [d.text.strip() for d in root.iter("DataItem")]
    assert items
    for it in items:
        name, path = it.split(":", 1)
        assert name == "run.h5" and path in f, path
print("outputs ok:", len(frames), "frames,", len(stress), "history rows")
PY
