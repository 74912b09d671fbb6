#!/usr/bin/env python3
"""Pictures of one bpm2d run folder (Debian's /usr/bin/python3, matplotlib, h5py).

    plot_run.py OUTDIR

Writes into OUTDIR:
  stress_strain.png    UCS / Brazilian: stress against axial strain, peak and the
                       secant-modulus chord marked (shear: shear stress against
                       shear displacement, shear_curve.png instead)
  failure_pattern.png  framed on the specimen (mm axes): discs light grey, tensile cracks
                       black, shear cracks red, platens, ejected discs at the frame edge
"""
import json
import math
import os
import sys

import h5py
import matplotlib
import numpy as np
import re

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402


def curve(out, h5, summary):
    hist = h5["history"]
    test = summary.get("test", "")
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    legend_axes = []  # second axes whose entries join the one legend, below the plot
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
        eb = summary.get("youngs_modulus_boundary_secant_pa")
        if eb and test == "ucs":
            peak = summary["peak_stress_pa"] / 1e6
            lo, hi = 0.25 * peak, 0.5 * peak
            # the curve drawn is the platens' strain, so the chord over it is the boundary
            # secant from 25% to 50% of the peak; E and nu are the strain gauge's
            i = next(k for k, v in enumerate(y) if v >= lo)
            j = next(k for k, v in enumerate(y) if v >= hi)
            ax.plot([x[i], x[j]], [y[i], y[j]], color="tab:orange", lw=3, alpha=0.7,
                    label="platen secant 25-50%%: %.2f GPa" % (eb / 1e9))
        if e and test == "ucs":
            nu = summary.get("poisson_ratio")
            # A 2D (plane) Poisson's ratio may reach 1, not 0.5 as in 3D.
            ax.plot([], [], " ", label="gauge E %.2f GPa%s (tangents at 50%%)"
                    % (e / 1e9, ", nu %.3f (2D bound: 1)" % nu if nu is not None else ""))
        ax.set_xlabel("axial strain (%)" if test == "ucs" else "platen closure / D (%)")
        ax.set_ylabel("stress (MPa)")
        if test == "ucs" and "lateral_strain" in hist:
            # lateral and volumetric strain (area change, dilation +) and the cracks, on a second axis
            lat = hist["lateral_strain"][:]
            vol = (1 - hist["axial_strain"][:]) * (1 + lat) - 1
            ax2 = ax.twinx()
            ax2.plot(x, lat * 100, color="tab:green", lw=0.8, ls="--", label="lateral strain")
            ax2.plot(x, vol * 100, color="tab:olive", lw=0.8, ls=":", label="volumetric strain")
            ax2.set_ylabel("lateral, volumetric strain (%)", color="tab:green")
            if "cracks_tensile" in hist:
                cracks = hist["cracks_tensile"][:] + hist["cracks_shear"][:]
                ax3 = ax.twinx()
                ax3.spines["right"].set_position(("axes", 1.18))
                ax3.plot(x, cracks, color="tab:purple", lw=0.8, label="cracks")
                ax3.set_ylabel("cracks", color="tab:purple")
                ax3.yaxis.set_major_locator(MaxNLocator(integer=True))  # a count: whole ticks
                ax3.set_ylim(bottom=0)
                legend_axes.append(ax3)
            legend_axes.append(ax2)
        name = "stress_strain.png"
    else:
        plt.close(fig)
        return
    k = int(max(range(len(y)), key=lambda n: y[n])) if len(y) else 0
    if len(y):
        ax.plot([x[k]], [y[k]], "o", color="tab:red", label="peak %.2f MPa" % y[k])
    title = run_title(h5, summary, "confining %.3g MPa" % (summary.get("confining_stress_pa", 0) / 1e6)
                      if test == "biaxial" else summary.get("status", "completed"))
    ax.set_title(title, fontsize=8)
    ax.grid(alpha=0.3)
    # One legend below the axes, where no curve runs (inside it covered the stress curve
    # near the peak, or the crack curve).
    handles, labels = ax.get_legend_handles_labels()
    for other in legend_axes:
        h2, l2 = other.get_legend_handles_labels()
        handles, labels = handles + h2, labels + l2
    ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=7, frameon=False)
    fig.tight_layout()
    mark_unfinished(fig, summary)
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


def frame_limits(x, y, r, x0, y0, r0, margin=0.08):
    """The view of the failure pattern: the specimen as it started (first frame's extent)
    grown by the strain it took and a margin, so a few ejected discs do not shrink the
    specimen to a corner. Returns (xmin, xmax, ymin, ymax, inside) with `inside` a mask of
    the discs in view (the rest are drawn at the frame edge and counted)."""
    w0 = (x0 + r0).max() - (x0 - r0).min()
    h0 = (y0 + r0).max() - (y0 - r0).min()
    pad = margin * max(w0, h0)
    xmin, xmax = (x0 - r0).min() - pad, (x0 + r0).max() + pad
    ymin, ymax = (y0 - r0).min() - pad, (y0 + r0).max() + pad
    inside = (x - r >= xmin) & (x + r <= xmax) & (y - r >= ymin) & (y + r <= ymax)
    return xmin, xmax, ymin, ymax, inside


def scene_value(h5, key):
    """A value of the scene stored in run.h5 (/parameters scene), as its text, or None."""
    text = h5["parameters"].attrs.get("scene", "")
    text = text.decode() if isinstance(text, bytes) else str(text)
    m = re.search(r"^\s*%s\s*=\s*\"?([^\"\n#]+)\"?" % re.escape(key), text, re.M)
    return m.group(1).strip() if m else None


def material_name(h5):
    """The run's material: the scene's [material] name, else the default Table 1."""
    text = h5["parameters"].attrs.get("scene", "")
    text = text.decode() if isinstance(text, bytes) else str(text)
    m = re.search(r"^\[material\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if not m:
        return "Table 1 concrete"
    name = re.search(r"^\s*name\s*=\s*\"([^\"]*)\"", m.group(1), re.M)
    bond = re.search(r"^\s*bond_model\s*=\s*\"([^\"]*)\"", m.group(1), re.M)
    label = name.group(1) if name and name.group(1) else "material of the scene"
    return label + (" (%s bonds)" % bond.group(1) if bond else "")


def specimen_size(h5, summary):
    """Width x height of the specimen in mm, from the first frame (a periodic cell: its size)."""
    if summary.get("periodic", 0) == 1:
        return summary.get("cell_width_m", 0) * 1e3, summary.get("cell_height_m", 0) * 1e3
    frames = sorted(h5["frames"].keys())
    if not frames:
        return 0, 0
    f0 = h5["frames"][frames[0]]
    x, y, r = f0["x"][:], f0["y"][:], f0["radius"][:]
    return ((x + r).max() - (x - r).min()) * 1e3, ((y + r).max() - (y - r).min()) * 1e3


def run_title(h5, summary, what):
    """Two title lines: the test, size, particle size and material; the run and the engine."""
    test = summary.get("test", "")
    w, h = specimen_size(h5, summary)
    size = "%.3g mm disc" % w if test == "brazilian" else "%.3g x %.3g mm" % (w, h)
    first = "%s%s %s, particle size %s, %s" % ("periodic " if summary.get("periodic", 0) == 1 else "", test, size,
                                               scene_value(h5, "particle_size") or "?", material_name(h5))
    second = "%s: %d discs, seed %s, bpm2d %s (%s)" % (what, summary.get("n_particles", 0), summary.get("seed", "?"),
                                                      summary.get("engine_version", "?"), summary.get("git_sha", "?"))
    return first + "\n" + second


def mark_unfinished(fig, summary):
    """A run that did not complete says so across its picture, with why."""
    status = summary.get("status", "completed")
    if status == "completed":
        return
    fig.text(0.5, 0.5, status.upper(), ha="center", va="center", fontsize=40, color="tab:red", alpha=0.25,
             rotation=20, transform=fig.transFigure)
    fig.text(0.5, 0.005, "%s: %s" % (status, summary.get("stop_reason", "")), ha="center", va="bottom", fontsize=7,
             color="tab:red", transform=fig.transFigure, wrap=True)


def pattern(out, h5, summary):
    frames = sorted(h5["frames"].keys())
    if not frames:
        return
    f0, f = h5["frames"][frames[0]], h5["frames"][frames[-1]]
    mm = 1e3
    x, y, r = f["x"][:] * mm, f["y"][:] * mm, f["radius"][:] * mm
    xmin, xmax, ymin, ymax, inside = frame_limits(x, y, r, f0["x"][:] * mm, f0["y"][:] * mm, f0["radius"][:] * mm)
    fig, ax = plt.subplots(figsize=(5, 6))
    ax.add_collection(EllipseCollection(2 * r[inside], 2 * r[inside], 0, units="xy",
                                        offsets=list(zip(x[inside], y[inside])), transOffset=ax.transData,
                                        facecolors="0.85", edgecolors="0.6", linewidths=0.2))
    ejected = int((~inside).sum())
    if ejected:  # at the frame's edge, where they left it
        ex = np.clip(x[~inside], xmin, xmax)
        ey = np.clip(y[~inside], ymin, ymax)
        ax.plot(ex, ey, ">", color="tab:purple", ms=5, clip_on=False, label="%d ejected disc%s (at the edge)" %
                (ejected, "" if ejected == 1 else "s"))
    c = h5["cracks"] if "cracks" in h5 else None
    if c is not None and len(c["x"]):
        # The test's cracks by type; bonds broken before it (genesis relaxing its locked-in
        # stress) apart, in a light colour (issue #15 item 4).
        start = int(h5["history"]["step"][0]) if "step" in h5["history"] and len(h5["history"]["step"]) else -1
        segs = {0: [], 1: [], "genesis": []}
        for cx, cy, a, ln, t, st in zip(c["x"][:] * mm, c["y"][:] * mm, c["angle"][:], c["length"][:] * mm,
                                        c["type"][:], c["step"][:]):
            dx, dy = 0.5 * ln * math.cos(a), 0.5 * ln * math.sin(a)
            segs[int(t) if st > start else "genesis"].append([(cx - dx, cy - dy), (cx + dx, cy + dy)])
        ax.add_collection(LineCollection(segs[0], colors="black", linewidths=1.0,
                                         label="tensile cracks (%d)" % len(segs[0])))
        ax.add_collection(LineCollection(segs[1], colors="red", linewidths=1.0, label="shear cracks (%d)" % len(segs[1])))
        if segs["genesis"]:
            ax.add_collection(LineCollection(segs["genesis"], colors="tab:orange", linewidths=0.6,
                                             label="broken in genesis (%d)" % len(segs["genesis"])))
    hist = h5["history"]
    test = summary.get("test", "")
    periodic = summary.get("periodic", 0) == 1
    if periodic and "axial_strain" in hist and len(hist["axial_strain"]):
        # A periodic cell: its outline where it ended (the discs wrap across its sides).
        w = summary.get("cell_width_m", 0) * mm * (1 + float(hist["lateral_strain"][-1]))
        h = summary.get("cell_height_m", 0) * mm * (1 - float(hist["axial_strain"][-1]))
        ax.plot([0, w, w, 0, 0], [0, 0, h, h, 0], color="0.3", lw=1.0, ls="--", label="periodic cell")
    elif test in ("ucs", "brazilian", "biaxial") and "axial_strain" in hist and len(hist["axial_strain"]):
        # The platens where they ended: they close symmetrically from the first frame's extent.
        strain = float(hist["axial_strain"][-1])
        y_lo, y_hi = (f0["y"][:] - f0["radius"][:]).min() * mm, (f0["y"][:] + f0["radius"][:]).max() * mm
        h = y_hi - y_lo
        for k, yp in enumerate((y_lo + 0.5 * h * strain, y_hi - 0.5 * h * strain)):
            ax.plot([xmin, xmax], [yp, yp], color="0.3", lw=2.5, solid_capstyle="butt",
                    label="platens" if k == 0 else None)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    cracks = (summary.get("cracks_tensile") or 0) + (summary.get("cracks_shear") or 0)
    ax.set_title(run_title(h5, summary, "%d cracks at %s" % (cracks, scene_value(h5, "platen_velocity") or "?")),
                 fontsize=7)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=7, frameon=False)
    fig.tight_layout()
    mark_unfinished(fig, summary)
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
