#!/usr/bin/env python3
"""Stability stress test: runs bpm2d on scenes built to be hard (steps past the stable
estimate, deep initial overlaps, wide size ratios, stiff shear ratios, a fast wall) and
checks that every run either completes or is stopped with a diagnosis, and that its
run.h5 is readable and holds no NaN (physics.md "Local damping and time integration").

    /usr/bin/python3 bench/stability.py BPM2D [--quick] [--out DIR] [--results DIR]

--quick is the short form CI runs (four cases, seconds). The full form writes
stability.md and stability.jsonl into --results (bench/results by default).
Exit status 0 when every case behaves as its expectation says, 1 otherwise.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

import h5py
import numpy as np

UCS_SMALL = """
[specimen]
shape = "rectangle"
width = "6 mm"
height = "12 mm"
particle_size = "{rmin} mm"
size_ratio = {ratio}

[material]
kn_over_ks = {knks}

[test]
kind = "ucs"
platen_velocity = "{velocity} m/s"

[run]
threads = 1
seed = 1
check_timestep = {check}
timestep_factor = {factor}

[output]
pictures = false
frames = 10
"""

# The same specimen from a packing file (the frame genesis left in a base run), so the
# time-step cases stress the loading, not the genesis.
UCS_FROM_FILE = """
[specimen]
shape = "file"
packing_file = "{packing}"
packing_group = "/frames/000000"

[bonds]
mode = "all"
gap = "1 um"

[test]
kind = "ucs"
platen_velocity = "0.016 m/s"

[run]
threads = 1
check_timestep = {check}
timestep_factor = {factor}

[output]
pictures = false
frames = 10
"""

OVERLAP_BOX = """
[specimen]
shape = "file"
packing_file = "{packing}"

[bonds]
mode = "none"

[test]
kind = "none"

[[walls]]
name = "floor"
x0 = "{x0} m"
y0 = "{y0} m"
x1 = "{x1} m"
y1 = "{y0} m"

[[walls]]
name = "right"
x0 = "{x1} m"
y0 = "{y0} m"
x1 = "{x1} m"
y1 = "{y1} m"

[[walls]]
name = "roof"
x0 = "{x1} m"
y0 = "{y1} m"
x1 = "{x0} m"
y1 = "{y1} m"

[[walls]]
name = "left"
x0 = "{x0} m"
y0 = "{y1} m"
x1 = "{x0} m"
y1 = "{y0} m"

[run]
threads = 1
steps = {steps}
track_energy = true

[output]
pictures = false
frames = 10
"""


def overlap_packing(path, fraction, n=20, r=0.5e-3):
    """A square lattice of n x n discs of radius r whose neighbours overlap by
    `fraction` of r (centre spacing 2r - fraction r), jittered so the push is not
    symmetric; returns the bounding box with a clearance of one radius."""
    rng = np.random.default_rng(7)
    pitch = 2 * r - fraction * r
    rows = []
    for i in range(n):
        for j in range(n):
            jitter = rng.uniform(-0.02, 0.02, 2) * r
            rows.append((i * pitch + jitter[0], j * pitch + jitter[1], r))
    with open(path, "w") as f:
        f.write("x,y,radius\n")
        for x, y, rad in rows:
            f.write(f"{x!r},{y!r},{rad!r}\n")
    lo = -2 * r
    hi = (n - 1) * pitch + 2 * r
    return lo, lo, hi, hi


def cases(quick):
    ucs = dict(rmin=0.27, ratio=1.56, knks=1.7, velocity=0.016, check="true", factor=0.8)
    out = []
    factors = [0.9, 2.0] if quick else [0.5, 0.9, 1.0, 1.2, 1.5, 2.0]
    for f in factors:
        p = dict(ucs, factor=f, check="true" if f <= 1 else "false")
        # Past the estimate a bonded packing's fastest mode grows: expect a diagnosis.
        out.append((f"timestep factor {f}", "ucs_file", p, "stable" if f <= 1.0 else "either"))
    for frac in ([0.5] if quick else [0.1, 0.3, 0.5]):
        out.append((f"initial overlap {frac:.0%} of R", "overlap", dict(fraction=frac), "stable"))
    if not quick:
        out.append(("initial overlap 95% of R", "overlap", dict(fraction=0.95), "stopped"))
        for ratio in [3, 5, 10]:
            out.append((f"size ratio {ratio}", "ucs", dict(ucs, rmin=0.1, ratio=ratio), "stable"))
        for knks in [1, 10, 100]:
            out.append((f"kn/ks {knks}", "ucs", dict(ucs, knks=knks), "stable"))
    out.append(("platen at 10 m/s", "ucs", dict(ucs, velocity=10), "stable"))
    return out


def nan_count(h5path):
    """NaN or inf values in every float dataset of the file (-1: unreadable)."""
    bad = 0
    try:
        with h5py.File(h5path, "r") as f:
            def visit(name, obj):
                nonlocal bad
                if isinstance(obj, h5py.Dataset) and obj.dtype.kind == "f":
                    bad += int(np.count_nonzero(~np.isfinite(obj[()])))
            f.visititems(visit)
    except OSError:
        return -1
    return bad


def run_case(bpm2d, work, name, kind, params, expect):
    slug = "".join(c if c.isalnum() else "_" for c in name)
    folder = os.path.join(work, slug)
    os.makedirs(folder, exist_ok=True)
    scene_path = os.path.join(folder, "scene.toml")
    if kind == "ucs":
        text = UCS_SMALL.format(**params)
    elif kind == "ucs_file":
        text = UCS_FROM_FILE.format(**params)
    else:
        packing = os.path.join(folder, "packing.csv")
        x0, y0, x1, y1 = overlap_packing(packing, params["fraction"])
        text = OVERLAP_BOX.format(packing=packing, x0=x0, y0=y0, x1=x1, y1=y1, steps=20000)
    with open(scene_path, "w") as f:
        f.write(text)
    out_dir = os.path.join(folder, "out")
    t0 = time.time()
    proc = subprocess.run([bpm2d, "run", scene_path, "--out", out_dir, "--quiet", "--overwrite"],
                          capture_output=True, text=True, timeout=600)
    wall = time.time() - t0
    summary = {}
    summary_path = os.path.join(out_dir, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    h5path = os.path.join(out_dir, "run.h5")
    bad = nan_count(h5path) if os.path.exists(h5path) else None
    message = (proc.stderr.strip().splitlines() or [""])[-1]
    outcome = "stable" if proc.returncode == 0 else ("stopped" if proc.returncode == 1 else "error")
    closure = summary.get("energy_closure_max")
    # A run past the stable step may only finish if its energy still balances: a
    # finished run that made energy would be a silent wrong answer.
    ok = outcome == expect or (expect == "either" and (outcome == "stopped" or (
        outcome == "stable" and closure is not None and closure < 0.01)))
    # A stopped run must say why and how to fix it, and leave a clean file if it made one.
    if outcome == "stopped":
        ok = ok and "unstable" in message and "Fix:" in message
    if bad is not None:
        ok = ok and bad == 0
    return {
        "case": name, "expect": expect, "outcome": outcome, "ok": ok, "exit": proc.returncode,
        "steps": summary.get("steps"), "wall_s": round(wall, 2),
        "peak_mpa": (summary.get("peak_stress_pa") or 0) / 1e6 if summary.get("peak_stress_pa") else None,
        "nan_in_file": bad, "closure": closure, "message": message[:300],
    }


def write_report(rows, results):
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(results, "stability.jsonl"), "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")
    with open(os.path.join(results, "stability.md"), "w") as f:
        f.write("# Stability stress test\n\n`/usr/bin/python3 bench/stability.py build/bin/bpm2d "
                "--results bench/results` (1 thread per run). *either*: a step past the estimate may run, "
                "but only with its energy balanced (closure under 1%), or be stopped with a diagnosis.\n\n")
        f.write("| case | expected | outcome | exit | steps | wall s | peak MPa | energy closure | NaN in run.h5 | diagnosis |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            peak = f"{r['peak_mpa']:.1f}" if r.get("peak_mpa") else ""
            closure = f"{r['closure']:.1e}" if r.get("closure") is not None else ""
            diag = r["message"].replace("|", "/") if r["outcome"] != "stable" else ""
            f.write(f"| {r['case']} | {r['expect']} | {r['outcome']} | {r['exit']} | {r['steps']} | "
                    f"{r['wall_s']} | {peak} | {closure} | {r['nan_in_file']} | {diag} |\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bpm2d")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="runs/stability")
    ap.add_argument("--results", default=None)
    ap.add_argument("--report-only", action="store_true", help="rewrite stability.md from stability.jsonl")
    a = ap.parse_args()
    if a.report_only:
        with open(os.path.join(a.results, "stability.jsonl")) as f:
            write_report([json.loads(line) for line in f], a.results)
        return 0
    os.makedirs(a.out, exist_ok=True)
    rows = []
    # The base specimen: genesis only (one step of a free run), its first frame kept.
    base = os.path.join(a.out, "base")
    os.makedirs(base, exist_ok=True)
    with open(os.path.join(base, "scene.toml"), "w") as f:
        f.write(UCS_SMALL.format(rmin=0.27, ratio=1.56, knks=1.7, velocity=0.016, check="true", factor=0.8)
                .replace('kind = "ucs"', 'kind = "none"').replace("platen_velocity", "# platen_velocity")
                .replace("seed = 1", "seed = 1\nsteps = 1"))
    subprocess.run([a.bpm2d, "run", os.path.join(base, "scene.toml"), "--out", os.path.join(base, "out"),
                    "--quiet", "--overwrite"], check=True)
    packing = os.path.abspath(os.path.join(base, "out", "run.h5"))
    for name, kind, params, expect in cases(a.quick):
        params = dict(params, packing=packing)
        r = run_case(a.bpm2d, a.out, name, kind, params, expect)
        rows.append(r)
        print(f"{'ok ' if r['ok'] else 'BAD'} {name}: {r['outcome']} (exit {r['exit']}, "
              f"{r['steps']} steps, {r['wall_s']} s, NaN in file: {r['nan_in_file']}) {r['message'][:160]}")
    if a.results:
        write_report(rows, a.results)
    return 0 if all(r["ok"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
