#!/usr/bin/env python3
"""A movie of one bpm2d run folder: `bpm2d movie OUTDIR` (or `--movie` on a run).

    make_movie.py OUTDIR [--out FILE] [--color displacement|force] [--fps N]

One movie frame per run.h5 frame: the discs coloured by their displacement since the
first frame (or by their force), the cracks drawn as they formed (tensile black, shear
red), and beside it the test's curve with a marker moving along it. Written as MP4 with
ffmpeg (Debian's ffmpeg), else as an animated GIF (Pillow); like every bpm2d output,
under a temporary name first and renamed when complete.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import frame_limits, run_title  # noqa: E402


def curve_columns(hist, test):
    """(x, y, x label, y label) of the test's curve, or None for a run without one."""
    if test == "direct_shear" and "shear_displacement" in hist:
        return hist["shear_displacement"][:] * 1e3, hist["shear_stress"][:] / 1e6, "shear displacement (mm)", \
            "shear stress (MPa)"
    if test == "biaxial" and "deviatoric_stress" in hist:
        return hist["axial_strain"][:] * 100, hist["deviatoric_stress"][:] / 1e6, "axial strain (%)", "q (MPa)"
    if "axial_strain" in hist and "stress" in hist:
        return hist["axial_strain"][:] * 100, hist["stress"][:] / 1e6, "axial strain (%)", "stress (MPa)"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--out", help="movie file (default OUTDIR/movie.mp4, or movie.gif without ffmpeg)")
    ap.add_argument("--color", choices=("displacement", "force"), default="displacement")
    ap.add_argument("--fps", type=int, default=8)
    a = ap.parse_args()
    if a.fps < 1 or a.fps > 120:
        sys.exit("make_movie.py: --fps = %d: must be 1 to 120" % a.fps)
    with open(os.path.join(a.outdir, "summary.json")) as fh:
        summary = json.load(fh)
    ffmpeg = shutil.which("ffmpeg")
    out = a.out or os.path.join(a.outdir, "movie.mp4" if ffmpeg else "movie.gif")
    gif = out.endswith(".gif")
    if not gif and not ffmpeg:
        sys.exit("make_movie.py: %s needs ffmpeg (apt-get install ffmpeg); or give --out FILE.gif" % out)
    with h5py.File(os.path.join(a.outdir, "run.h5"), "r") as h5:
        names = sorted(h5["frames"].keys())
        if not names:
            sys.exit("make_movie.py: %s/run.h5 holds no frames" % a.outdir)
        f0 = h5["frames"][names[0]]
        mm = 1e3
        ids0 = f0["id"][:]
        x0, y0, r0 = f0["x"][:] * mm, f0["y"][:] * mm, f0["radius"][:] * mm
        hist = h5["history"]
        test = summary.get("test", "")
        curve = curve_columns(hist, test)
        steps = hist["step"][:] if "step" in hist else None
        cracks = h5["cracks"] if "cracks" in h5 else None
        if cracks is not None and len(cracks["x"]):
            cx, cy = cracks["x"][:] * mm, cracks["y"][:] * mm
            ca, cl, ct = cracks["angle"][:], cracks["length"][:] * mm, cracks["type"][:]
            dx, dy = 0.5 * cl * np.cos(ca), 0.5 * cl * np.sin(ca)
            segments = np.stack([np.stack([cx - dx, cy - dy], 1), np.stack([cx + dx, cy + dy], 1)], 1)
        else:
            segments, ct = np.zeros((0, 2, 2)), np.zeros(0)
        # One colour scale for the whole movie: the last frame's largest value.
        fl = h5["frames"][names[-1]]
        pos0 = dict(zip(ids0.tolist(), zip(x0, y0)))

        def values(f):
            if a.color == "force":
                return np.hypot(f["fx"][:], f["fy"][:])
            ref = np.array([pos0.get(i, (x, y)) for i, x, y in zip(f["id"][:].tolist(), f["x"][:] * mm, f["y"][:] * mm)])
            return np.hypot(f["x"][:] * mm - ref[:, 0], f["y"][:] * mm - ref[:, 1])

        vmax = float(np.percentile(values(fl), 99)) or 1.0
        xl = fl["x"][:] * mm
        xmin, xmax, ymin, ymax, _ = frame_limits(xl, fl["y"][:] * mm, fl["radius"][:] * mm, x0, y0, r0)
        title = run_title(h5, summary, "movie")
        tmp = tempfile.mkdtemp(prefix="bpm2d-movie-")
        try:
            pngs = []
            for k, name in enumerate(names):
                f = h5["frames"][name]
                fig, (axd, axc) = plt.subplots(1, 2, figsize=(9, 5), gridspec_kw={"width_ratios": [1, 1.2]})
                x, y, r = f["x"][:] * mm, f["y"][:] * mm, f["radius"][:] * mm
                discs = EllipseCollection(2 * r, 2 * r, 0, units="xy", offsets=list(zip(x, y)),
                                          transOffset=axd.transData, cmap="viridis", linewidths=0)
                discs.set_array(values(f))
                discs.set_clim(0, vmax)
                axd.add_collection(discs)
                n = int(f.attrs["n_cracks"])
                if n:
                    axd.add_collection(LineCollection(segments[:n], colors=np.where(ct[:n] == 1, "red", "black"),
                                                      linewidths=0.8))
                axd.set_xlim(xmin, xmax)
                axd.set_ylim(ymin, ymax)
                axd.set_aspect("equal")
                axd.set_xlabel("x (mm)")
                axd.set_ylabel("y (mm)")
                fig.colorbar(discs, ax=axd, fraction=0.046,
                             label="displacement (mm)" if a.color == "displacement" else "force (N)")
                axd.set_title("step %d, %d cracks" % (int(f.attrs["step"]), n), fontsize=8)
                if curve is not None:
                    cxv, cyv, xlab, ylab = curve
                    axc.plot(cxv, cyv, color="tab:blue", lw=1.0)
                    at = int(np.searchsorted(steps, int(f.attrs["step"]))) if steps is not None else 0
                    at = min(max(at, 0), len(cxv) - 1) if len(cxv) else 0
                    if len(cxv):
                        axc.plot([cxv[at]], [cyv[at]], "o", color="tab:red", ms=7)
                    axc.set_xlabel(xlab)
                    axc.set_ylabel(ylab)
                    axc.grid(alpha=0.3)
                else:
                    axc.axis("off")
                fig.suptitle(title, fontsize=8)
                fig.tight_layout()
                png = os.path.join(tmp, "frame_%05d.png" % k)
                fig.savefig(png, dpi=100)
                plt.close(fig)
                pngs.append(png)
            part = out + ".tmp" + (".gif" if gif else ".mp4")
            if gif:
                from PIL import Image
                frames = [Image.open(p) for p in pngs]
                frames[0].save(part, save_all=True, append_images=frames[1:], duration=int(1000 / a.fps), loop=0)
            else:
                # pad: even pixel sizes, which H.264 in yuv420p needs.
                cmd = [ffmpeg, "-loglevel", "error", "-y", "-framerate", str(a.fps), "-i",
                       os.path.join(tmp, "frame_%05d.png"), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                       "-c:v", "libx264", "-pix_fmt", "yuv420p", part]
                rc = subprocess.run(cmd).returncode
                if rc != 0:
                    sys.exit("make_movie.py: ffmpeg failed (exit %d) writing %s" % (rc, part))
            os.replace(part, out)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
    print("movie: %s (%d frames at %d fps)" % (out, len(names), a.fps))


if __name__ == "__main__":
    main()
