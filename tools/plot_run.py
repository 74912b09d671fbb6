#!/usr/bin/env python3
"""Pictures of one bpm2d run folder (Debian's /usr/bin/python3, matplotlib, h5py).

    plot_run.py OUTDIR

Writes into OUTDIR:
  stress_strain.png    UCS / Brazilian: stress against axial strain, peak and the
                       secant-modulus chord marked (shear: shear stress against
                       shear displacement, shear_curve.png instead)
  failure_pattern.png  discs light grey, tensile cracks black, shear cracks red
"""
import json
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402


def curve(out, h5, summary):
    hist = h5["history"]
    test = summary.get("test", "")
    fig, ax = plt.subplots(figsize=(5.5, 4))
    if test == "direct_shear":
        x = hist["shear_displacement"][:] * 1e3
        y = hist["shear_stress"][:] / 1e6
        ax.plot(x, y, color="tab:blue", lw=1.2, label="shear stress")
        if "normal_stress" in hist:
            ax.plot(x, hist["normal_stress"][:] / 1e6, color="tab:grey", lw=0.8, label="normal stress")
        ax.set_xlabel("shear displacement (mm)")
        ax.set_ylabel("stress (MPa)")
        name = "shear_curve.png"
    elif test == "biaxial":
        # deviatoric stress against axial strain, and the strains that show dilatancy
        x = hist["axial_strain"][:] * 100
        y = hist["deviatoric_stress"][:] / 1e6
        ax.plot(x, y, color="tab:blue", lw=1.2, label="deviatoric stress q")
        ax.plot(x, hist["confining_stress"][:] / 1e6, color="tab:grey", lw=0.8, label="confining stress (measured)")
        ax.set_xlabel("axial strain (%)")
        ax.set_ylabel("stress (MPa)")
        ax2 = ax.twinx()
        ax2.plot(x, hist["volumetric_strain"][:] * 100, color="tab:green", lw=0.8, ls="--")
        ax2.set_ylabel("volumetric strain (%, dilation +)", color="tab:green")
        name = "stress_strain.png"
    elif "axial_strain" in hist:
        x = hist["axial_strain"][:] * 100
        y = hist["stress"][:] / 1e6
        ax.plot(x, y, color="tab:blue", lw=1.2, label="axial stress" if test == "ucs" else "2F/(pi D t)")
        e = summary.get("youngs_modulus_pa")
        if e and test == "ucs":
            peak = summary["peak_stress_pa"] / 1e6
            lo, hi = 0.25 * peak, 0.5 * peak
            # the secant chord from 25% to 50% of the peak, drawn over the curve
            i = next(k for k, v in enumerate(y) if v >= lo)
            j = next(k for k, v in enumerate(y) if v >= hi)
            ax.plot([x[i], x[j]], [y[i], y[j]], color="tab:orange", lw=3, alpha=0.7,
                    label="E = %.2f GPa (secant 25-50%%)" % (e / 1e9))
        ax.set_xlabel("axial strain (%)" if test == "ucs" else "platen closure / D (%)")
        ax.set_ylabel("stress (MPa)")
        name = "stress_strain.png"
    else:
        plt.close(fig)
        return
    k = int(max(range(len(y)), key=lambda n: y[n])) if len(y) else 0
    if len(y):
        ax.plot([x[k]], [y[k]], "o", color="tab:red", label="peak %.2f MPa" % y[k])
    title = "%s: %d discs" % (test, summary.get("n_particles", 0))
    if test == "biaxial":
        title += ", confining %.3g MPa" % (summary.get("confining_stress_pa", 0) / 1e6)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    save(fig, os.path.join(out, name))
    plt.close(fig)


class WriteFailed(Exception):
    pass


def save(fig, path):
    """Like every bpm2d output: PATH.tmp, flushed and synced, then renamed (docs/outputs.md)."""
    tmp = path + ".tmp"
    if os.environ.get("BPM2D_INJECT_WRITE_FAILURE") == os.path.basename(path):
        raise WriteFailed("disk full / write failed: %s (injected by BPM2D_INJECT_WRITE_FAILURE)" % tmp)
    try:
        with open(tmp, "wb") as fh:
            fig.savefig(fh, dpi=110, format="png")
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as e:
        raise WriteFailed("disk full / write failed: %s (%s)" % (tmp, e.strerror or e))


def pattern(out, h5, summary):
    frames = sorted(h5["frames"].keys())
    if not frames:
        return
    f = h5["frames"][frames[-1]]
    x, y, r = f["x"][:], f["y"][:], f["radius"][:]
    fig, ax = plt.subplots(figsize=(5, 6))
    ax.add_collection(EllipseCollection(2 * r, 2 * r, 0, units="xy", offsets=list(zip(x, y)),
                                        transOffset=ax.transData, facecolors="0.85",
                                        edgecolors="0.6", linewidths=0.2))
    c = h5["cracks"] if "cracks" in h5 else None
    if c is not None and len(c["x"]):
        segs = {0: [], 1: []}
        for cx, cy, a, ln, t in zip(c["x"][:], c["y"][:], c["angle"][:], c["length"][:], c["type"][:]):
            dx, dy = 0.5 * ln * math.cos(a), 0.5 * ln * math.sin(a)
            segs[int(t)].append([(cx - dx, cy - dy), (cx + dx, cy + dy)])
        ax.add_collection(LineCollection(segs[0], colors="black", linewidths=1.0, label="tensile"))
        ax.add_collection(LineCollection(segs[1], colors="red", linewidths=1.0, label="shear"))
    ax.set_xlim(x.min() - 2 * r.max(), x.max() + 2 * r.max())
    ax.set_ylim(y.min() - 2 * r.max(), y.max() + 2 * r.max())
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title("cracks: %d tensile (black), %d shear (red)" %
                 (summary.get("cracks_tensile") or 0, summary.get("cracks_shear") or 0), fontsize=9)
    fig.tight_layout()
    save(fig, os.path.join(out, "failure_pattern.png"))
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py OUTDIR")
    out = sys.argv[1]
    with open(os.path.join(out, "summary.json")) as fh:
        summary = json.load(fh)
    try:
        with h5py.File(os.path.join(out, "run.h5"), "r") as h5:
            curve(out, h5, summary)
            pattern(out, h5, summary)
    except WriteFailed as e:
        # Exit 3: the run's caller ends with exit 1 (a failed write), where any other
        # failure of this script only costs the pictures (a warning).
        print("plot_run.py: %s" % e, file=sys.stderr)
        sys.exit(3)


if __name__ == "__main__":
    main()
