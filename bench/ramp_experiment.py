#!/usr/bin/env python3
"""Issue #34 item 5, an experiment for the next step of the loading control: the
quasi-static control's speed changes made as ramps instead of steps, through the Python
module's per-step callback (no engine change).

    PYTHONPATH=build/python /usr/bin/python3 bench/ramp_experiment.py SEED RAMP_STEPS [WIDTH_M]

Builds the calibrated Table-2 material's specimen (WIDTH x 2 WIDTH, Rmin 0.27 mm) and runs
the UCS with loading "quasi_static" (or $LOADING). Whenever the control sets a new platen speed, the
callback moves the platens from the speed applied so far to the new one linearly over
RAMP_STEPS steps (0: the control's own steps). Prints E, the UCS, the steps and the
modulus-window warning. Results: bench/results/accuracy_loading_weak/ramp_experiment.md.
"""
import os
import sys
import time
import tomllib

import bpm2d

seed, ramp = int(sys.argv[1]), int(sys.argv[2])
width = float(sys.argv[3]) if len(sys.argv) > 3 else 0.054
# The material file itself, so the experiment follows its calibration. Its quantities are
# "value unit" strings in the few units it uses; the rest are plain numbers or names.
UNITS = {"kg/m3": 1.0, "Pa": 1.0, "MPa": 1e6, "GPa": 1e9}
path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "specimens", "materials", "table2_calibrated.toml")
with open(path, "rb") as f:
    table = tomllib.load(f)["material"]
keys = {}
for key, value in table.items():
    if isinstance(value, str) and key not in ("name", "contact_model", "bond_model"):
        number, unit = value.split()
        value = float(number) * UNITS[unit]
    keys[key] = value
mat = bpm2d.Material(**keys)
sim = bpm2d.Simulation(seed=seed)  # the strengths are drawn with the settings seed
sim.add_material(mat)
sim.build_specimen(width=width, height=2 * width, seed=seed)
state = {"platens": None, "applied": None, "start": 0.0, "target": None, "k": 0}


def before(s):
    if ramp <= 0 or s.n_walls < 2:
        return
    if state["platens"] is None:
        state["platens"] = [k for k in range(s.n_walls) if "platen" in s.wall(k)["name"]]
    bottom, top = state["platens"]
    vy = s.wall(bottom)["vy"]
    if state["applied"] is None:
        state["applied"] = vy
        return
    if vy != state["applied"]:  # the control set a new speed at this sample
        state["start"], state["target"], state["k"] = state["applied"], vy, 0
    if state["target"] is not None:
        state["k"] += 1
        f = min(1.0, state["k"] / ramp)
        v = state["start"] + (state["target"] - state["start"]) * f
        s.set_wall_velocity(bottom, 0, v)
        s.set_wall_velocity(top, 0, -v)
        state["applied"] = v
        if f >= 1:
            state["target"] = None


sim.set_step_callbacks(before=before)
t0 = time.time()
r = bpm2d.run_ucs(sim, loading=os.environ.get("LOADING", "quasi_static"))
warned = [w for w in r.get("warnings", []) if "platen speed" in w]
print("seed %d ramp %d: E %.4f GPa, UCS %.3f MPa, %d steps, %.0f s, %s" % (
    seed, ramp, r["youngs_modulus_pa"] / 1e9, r["peak_stress_pa"] / 1e6, r["steps"], time.time() - t0,
    warned[0][:60] + "..." if warned else "no window warning"))
