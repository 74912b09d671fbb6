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
    # Self-describing (issue #17 item 2): units and description on every group and
    # dataset; frames chunked and gzip-compressed; counts and steps integer; one
    # kinetic-energy column; per-frame walls, pairs (force and bond state) and cracks.
    assert f.attrs["format_version"] == 3
    objects = []
    f.visititems(lambda name, obj: objects.append((name, obj)))
    for name, obj in objects:
        assert "units" in obj.attrs and "description" in obj.attrs, name
        assert obj.attrs["description"] not in ("", "not documented"), name
    datasets = [(n, o) for n, o in objects if isinstance(o, h5py.Dataset)]
    framed = [(n, o) for n, o in datasets if n.startswith("frames/") and o.size > 0 and o.dtype.kind != "O"]
    assert framed
    for name, d in framed:
        assert d.chunks is not None and d.compression == "gzip", name
    for name in ("history/step", "history/intact_bonds", "history/cracks_tensile", "history/cracks_shear",
                 "cracks/step", "cracks/type", "bonds/bond_state", "frames/%s/id" % frames[-1]):
        assert f[name].dtype.kind == "i", (name, f[name].dtype)
    kinetic = [k for k in f["history"].keys() if "kinetic" in k]
    assert kinetic == ["kinetic_energy"], kinetic
    assert len(last["walls/x0"]) == 2 and last["walls/force"].shape == (2, 3)
    assert last["position"].shape == (s["n_particles"], 3) and last["velocity"].shape == (s["n_particles"], 3)
    pairs = last["contacts"]
    states = set(pairs["bond_state"][:].tolist())
    assert len(pairs["id_a"]) > 0 and states <= {0, 1, 2, 3} and 1 in states
    # (a broken pair that drifted apart past the skin leaves the contact list)
    assert (pairs["bond_state"][:] >= 2).sum() <= s["n_bonds_broken"]
    assert last.attrs["n_cracks"] == len(last["cracks/type"]) == s["n_bonds_broken"]
print("outputs ok:", len(frames), "frames,", len(stress), "history rows,", len(datasets), "datasets described")
PY
