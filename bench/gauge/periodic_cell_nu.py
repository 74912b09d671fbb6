#!/usr/bin/env python3
"""Is nu's seed scatter at 25x50 mm the gauge's or the material's? (issue #34)

    /usr/bin/python3 bench/gauge/periodic_cell_nu.py OUT

For every periodic biaxial run in OUT (bench/gauge/run_gauge_validation.sh), the tangent
nu over its own window (40-60% of its peak) two ways: from the strain gauge on the middle
half of the cell (summary.json poisson_ratio) and from the cell's own lengths, which
every disc of the cell sets (history axial_strain, lateral_strain). Prints, per
material, the seed mean and standard deviation of both with the 90% confidence interval
of the standard deviation. If the whole cell scatters as much as its middle half, the
scatter is the specimens', not the gauge's.
"""
import glob
import json
import os
import sys

import h5py
import numpy as np
from scipy.stats import chi2


def interval(sd, n):
    return sd * np.sqrt((n - 1) / chi2.ppf(0.95, n - 1)), sd * np.sqrt((n - 1) / chi2.ppf(0.05, n - 1))


def main():
    out = sys.argv[1]
    lines = ["| material | seeds | gauge nu (middle half) | cell nu (every disc) |", "|---|---|---|---|"]
    for mat in ("table1_concrete", "table2_calibrated"):
        gauge, cell = [], []
        for d in sorted(glob.glob(os.path.join(out, "periodic_%s_25x50_s*" % mat))):
            try:
                with open(os.path.join(d, "summary.json")) as f:
                    s = json.load(f)
            except (OSError, json.JSONDecodeError):
                continue
            if s.get("status") != "completed" or "poisson_ratio" not in s:
                continue
            with h5py.File(os.path.join(d, "run.h5"), "r") as h5:
                h = {k: h5["history"][k][:] for k in ("deviatoric_stress", "axial_strain", "lateral_strain")}
            q = h["deviatoric_stress"]
            peak = int(np.argmax(q))
            rows = (np.arange(len(q)) <= peak) & (q >= 0.4 * q[peak]) & (q <= 0.6 * q[peak])
            if rows.sum() < 3:
                continue
            gauge.append(s["poisson_ratio"])
            cell.append(float(np.polyfit(h["axial_strain"][rows], h["lateral_strain"][rows], 1)[0]))

        def text(v):
            v = np.array(v)
            sd = v.std(ddof=1)
            lo, hi = interval(sd, len(v))
            return "%.3f +- %.4f (90%%: %.4f-%.4f)" % (v.mean(), sd, lo, hi)

        if len(gauge) > 2:
            lines.append("| %s | %d | %s | %s |" % (mat, len(gauge), text(gauge), text(cell)))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
