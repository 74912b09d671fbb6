#!/usr/bin/env python3
"""Reads bench/trajectory_compare.sh's checkpoints (OUT/default/state_stepN.h5 and
OUT/reference/...) and writes OUT/trajectory.md: per checkpoint the largest and the RMS
difference of the disc centres between the two builds, in m and in units of Rmin, matched
by disc id. Needs h5py and numpy (/usr/bin/python3)."""
import glob
import os
import re
import sys

import h5py
import numpy as np


def positions(path):
    with h5py.File(path, "r") as f:
        ids = f["particles/id"][()]
        order = np.argsort(ids)
        x, y, r = (f["particles/" + k][()][order] for k in ("x", "y", "radius"))
        return ids[order], x, y, r


def main(out):
    steps = {}
    for build in ("default", "reference"):
        for p in glob.glob(os.path.join(out, build, "state_step*.h5")):
            steps.setdefault(int(re.search(r"step0*(\d+)", p).group(1)), {})[build] = p
    rows = ["# Default (float slots) against reference (double) along one trajectory", "",
            "`bash bench/trajectory_compare.sh DEFAULT REFERENCE OUTDIR`: the same packing, bonded, loaded as a UCS "
            "at 0.016 m/s; disc centres compared by id at each checkpoint.", "",
            "| step | discs | max \\|dx\\| (m) | max / Rmin | RMS / Rmin |", "|---|---|---|---|---|"]
    for s in sorted(steps):
        if len(steps[s]) < 2:
            continue
        ia, xa, ya, ra = positions(steps[s]["default"])
        ib, xb, yb, rb = positions(steps[s]["reference"])
        if not np.array_equal(ia, ib):
            rows.append(f"| {s} | ids differ | | | |")
            continue
        d = np.hypot(xa - xb, ya - yb)
        rmin = ra.min()
        rows.append(f"| {s} | {len(ia)} | {d.max():.3e} | {d.max() / rmin:.3e} | {np.sqrt((d ** 2).mean()) / rmin:.3e} |")
    text = "\n".join(rows) + "\n"
    open(os.path.join(out, "trajectory.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main(sys.argv[1])
