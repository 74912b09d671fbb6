#!/usr/bin/env python3
"""calibration.png of a `bpm2d calibrate` folder: each target's measured value (seed mean
with its standard error) over the iterations, against the target and its tolerance band.
Usage: plot_calibration.py DIR (reads DIR/calibration.json)."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

def value(v):
    """A number of calibration.json (NaN is written as null)."""
    return float("nan") if v is None else float(v)


PROPERTIES = [("youngs_modulus_gpa", "youngs_modulus_se", "E (GPa)"), ("poisson_ratio", "poisson_ratio_se", "nu"),
              ("ucs_mpa", "ucs_se", "UCS (MPa)"), ("bts_mpa", "bts_se", "BTS (MPa)")]


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "calibration.json")) as fh:
        log = json.load(fh)
    targets, rows = log["targets"], log["iterations"]
    asked = [p for p in PROPERTIES if not math.isnan(value(targets.get(p[0])))]
    if not asked or not rows:
        return
    fig, axes = plt.subplots(1, len(asked), figsize=(3.2 * len(asked), 3), squeeze=False)
    for ax, (key, se_key, label) in zip(axes[0], asked):
        it = [r["iteration"] for r in rows]
        y = [value(r.get(key)) for r in rows]
        e = [0 if math.isnan(value(r.get(se_key))) else value(r.get(se_key)) for r in rows]
        t = targets[key]
        band = log["nu_tolerance"] if key == "poisson_ratio" else log["tolerance"] * t
        ax.axhspan(t - band, t + band, color="tab:green", alpha=0.2, label="target +- tolerance")
        ax.axhline(t, color="tab:green", lw=1)
        ax.errorbar(it, y, yerr=e, marker="o", color="tab:blue", capsize=3, label="measured (seed mean)")
        ax.set_xlabel("iteration")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_title(label, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("bpm2d calibrate: %s" % log.get("outcome", ""), fontsize=10)
    fig.tight_layout()
    tmp = os.path.join(out, "calibration.png.tmp")
    fig.savefig(tmp, dpi=110, format="png")
    os.replace(tmp, os.path.join(out, "calibration.png"))


if __name__ == "__main__":
    main()
