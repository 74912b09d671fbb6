#!/usr/bin/env python3
"""Compares two bpm2d output folders bit for bit: every value of summary.json and every
dataset and attribute of run.h5, except the few that are wall-clock readings or name the
build (docs/physics-notes.md "Reproducibility").

Usage: compare_runs.py DIR_A DIR_B      exit 0 when equal, 1 with the differences listed.
Needs Debian's python3 with h5py and numpy (/usr/bin/python3).
"""
import json
import os
import sys

import h5py
import numpy as np

# Readings of the clock and descriptions of the binary: not results.
NOT_RESULTS = {"wall_time_s", "particle_steps_per_s", "genesis_seconds", "git_sha", "engine_version"}


def same_value(a, b):
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (a != a and b != b)
    return a == b


def compare_json(a, b, where, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k in NOT_RESULTS:
                continue
            if k not in a or k not in b:
                out.append(f"{where}/{k}: only in {'B' if k not in a else 'A'}")
            else:
                compare_json(a[k], b[k], f"{where}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            compare_json(x, y, f"{where}[{i}]", out)
    elif not same_value(a, b):
        out.append(f"{where}: {a!r} != {b!r}")


def same_array(x, y):
    if x.shape != y.shape or x.dtype != y.dtype:
        return False
    if x.dtype.kind in "fc":  # the bytes: NaN equals NaN, -0 differs from +0
        return np.ascontiguousarray(x).tobytes() == np.ascontiguousarray(y).tobytes()
    return np.array_equal(x, y)


def compare_h5(pa, pb, out):
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if names_a != names_b:
            only = sorted(set(names_a) ^ set(names_b))
            out.append(f"run.h5: {len(names_a)} against {len(names_b)} objects; differing: {only[:5]}")
        for name in [""] + [n for n in names_a if n in set(names_b)]:
            oa, ob = (fa[name], fb[name]) if name else (fa, fb)
            for k in sorted(set(oa.attrs) | set(ob.attrs)):
                if k in NOT_RESULTS:
                    continue
                if k not in oa.attrs or k not in ob.attrs:
                    out.append(f"run.h5 /{name} @{k}: missing on one side")
                    continue
                va, vb = np.asarray(oa.attrs[k]), np.asarray(ob.attrs[k])
                if not same_array(va, vb):
                    out.append(f"run.h5 /{name} @{k}: {va!r} != {vb!r}")
            if isinstance(oa, h5py.Dataset):
                xa, xb = oa[()], ob[()]
                xa, xb = np.asarray(xa), np.asarray(xb)
                if not same_array(xa, xb):
                    diff = ""
                    if xa.shape == xb.shape and xa.dtype.kind == "f":
                        d = np.abs(xa.astype(float) - xb.astype(float))
                        diff = f" (max |difference| {np.nanmax(d):.3g} at {np.unravel_index(np.nanargmax(d), d.shape)})"
                    out.append(f"run.h5 /{name}: differs{diff}")


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    a, b = argv[1], argv[2]
    out = []
    ja, jb = (json.load(open(os.path.join(d, "summary.json"))) for d in (a, b))
    compare_json(ja, jb, "summary.json", out)
    if os.path.exists(os.path.join(a, "run.h5")) or os.path.exists(os.path.join(b, "run.h5")):
        compare_h5(os.path.join(a, "run.h5"), os.path.join(b, "run.h5"), out)
    if out:
        print(f"compare_runs: {a} and {b} differ in {len(out)} places:")
        for line in out[:40]:
            print("  " + line)
        return 1
    print(f"compare_runs: {a} and {b} are the same to the bit (summary.json, run.h5)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
