#!/usr/bin/env python3
"""The report of `bpm2d study paper` (Debian's /usr/bin/python3: numpy, h5py, matplotlib).

    study_report.py DIR [--include-flagged] [--include-small] [--margin F]

Reads DIR/study.json and every DIR/cases/<case>/{summary.json,run.h5}; writes
DIR/report.md, DIR/tables/*.csv and DIR/figures/*.png: the counterparts of the paper's
Figs. 8-10 with error bars (mean +- one standard deviation over seeds), failure-pattern
panels like Figs. 2-7 (tensile cracks black, shear red), tensile against shear crack
counts, and a measured verdict on each of the paper's claims (a)-(f) by the rule of
docs/study/README.md "Verdict rule" (tools/study_stats.py: weighted least squares, the
slope test, TOST against a margin of F of the mean over the range (default 0.05), Holm's
correction over the claims).

A case whose summary.json carries warnings (docs/physics.md "Moduli and crack
thresholds": energy closure, no failure, nu outside (0, 1), ...) is flagged: listed with
its warnings and left out of every fit and verdict, unless --include-flagged. Specimens
under 10 particles across, and the pattern metrics of runs with fewer than 50 cracks,
are left out of the fits too (reported; --include-small puts them back); the report
gives the verdicts both ways.
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_stats  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

PAPER_BTS_NUMERICAL, PAPER_BTS_LAB = 3.6, 3.2  # MPa, the paper's Table 2

# The summary fields a case row carries (those before 0.3 lack the gauge's: left empty).
MEASURED = ("status", "peak_stress_pa", "cracks_tensile", "cracks_shear", "n_particles", "youngs_modulus_pa",
            "poisson_ratio", "wall_time_s", "steps", "energy_closure_max", "stop_reason",
            "youngs_modulus_secant_pa", "poisson_ratio_secant", "youngs_modulus_boundary_secant_pa",
            "poisson_ratio_boundary_secant", "modulus_stress_from_pa", "modulus_stress_to_pa",
            "strain_at_peak", "platen_strain_at_peak", "crack_initiation_stress_cracks_pa",
            "crack_initiation_stress_lateral_pa", "crack_damage_stress_pa", "crack_damage_stress_specimen_pa",
            "cracks_at_peak", "youngs_modulus_platen_stress_pa", "normal_stress_pa", "normal_stress_max_deviation")


def load(folder):
    with open(os.path.join(folder, "study.json")) as f:
        study = json.load(f)
    rows = []
    for c in study["cases"]:
        d = os.path.join(folder, "cases", c["name"])
        row = dict(c)
        row["ok"] = False
        try:
            with open(os.path.join(d, "summary.json")) as f:
                s = json.load(f)
            row.update({k: s.get(k) for k in MEASURED})
            row["warnings"] = s.get("warnings") or []
            row["ok"] = s.get("status") == "completed" and s.get("peak_stress_pa") is not None
            row["case_wall_s"] = s.get("wall_time_s") or 0
            with h5py.File(os.path.join(d, "run.h5"), "r") as h5:
                fr = h5["frames"][sorted(h5["frames"].keys())[0]]
                x, y, r = fr["x"][:], fr["y"][:], fr["radius"][:]
                row["extent"] = (float((x - r).min()), float((x + r).max()), float((y - r).min()),
                                 float((y + r).max()))
                cr = h5["cracks"]
                row["cracks"] = {k: cr[k][:] for k in ("x", "y", "angle", "length", "type")} if len(cr["x"]) else None
        except (OSError, KeyError, ValueError, json.JSONDecodeError) as e:
            row["error"] = str(e)
        rows.append(row)
    return study, rows


def pattern_metrics(row):
    """Where the cracks of a UCS case lie. end_fraction: the share in the top and bottom
    fifths of the height (0.4 if spread evenly). diagonality: |sin 2 theta| (1 - l2/l1) of
    the crack cloud's principal axes (theta from the horizontal): near 0 for cracks spread
    over the specimen or along its axis, towards 1 for one inclined band."""
    c = row.get("cracks")
    if c is None or len(c["x"]) < 5:
        return None
    x0, x1, y0, y1 = row["extent"]
    v = (c["y"] - y0) / (y1 - y0)
    end = float(np.mean((v < 0.2) | (v > 0.8)))
    pts = np.vstack([c["x"], c["y"]])
    cov = np.cov(pts)
    w, vec = np.linalg.eigh(cov)
    major = vec[:, 1]
    theta = math.atan2(abs(major[1]), abs(major[0]))
    elong = 1 - w[0] / w[1] if w[1] > 0 else 0
    return {"end_fraction": end, "diagonality": abs(math.sin(2 * theta)) * elong,
            "angle_deg": math.degrees(theta)}


SMALL_WARNING = "mean particle diameters across (under 10)"
SERVO_FLAG = 0.02  # the shear servo's largest relative deviation from its normal stress flagged
MIN_PATTERN_CRACKS = 50


def is_small(row):
    """A specimen under 10 particles across (its summary's warning): a lattice of a few grains."""
    return any(SMALL_WARNING in w for w in row.get("warnings") or [])


def cases_of(rows, key, value):
    """[(x, [values over seeds]), ...] of rows grouped by key (value: a function of a row,
    None where the row has none)."""
    out = {}
    for r in rows:
        v = value(r)
        if v is not None:
            out.setdefault(key(r), []).append(v)
    return sorted(out.items())


def claim_figure(path, parts, title):
    """One panel per metric: every seed's value, the weighted fit and its 95% band (from
    the slope's interval about the weighted centre), the verdict in the title."""
    fig, axes = plt.subplots(1, len(parts), figsize=(4.4 * len(parts), 3.3), squeeze=False)
    for ax, (cases, d, xlabel, ylabel, xform) in zip(axes[0], parts):
        for x, vals in cases:
            ax.plot([xform(x)] * len(vals), vals, "o", color="tab:blue", ms=3, alpha=0.6)
        tr = d.get("trend")
        if tr:
            xs = np.linspace(tr["x_lo"], tr["x_hi"], 50)
            fit = tr["intercept"] + tr["slope"] * xs
            # The band of the slope: the line turned to either end of the slope's 95% interval
            # about the middle of the range (the intercept's own error is not drawn).
            centre = tr["x_lo"] + 0.5 * (tr["x_hi"] - tr["x_lo"])
            half = (tr["hi95"] - tr["slope"]) * np.abs(xs - centre)
            ax.plot([xform(x) for x in xs], fit, color="tab:red", lw=1.2, label="weighted fit")
            ax.fill_between([xform(x) for x in xs], fit - half, fit + half, color="tab:red", alpha=0.15,
                            label="95% band of the slope")
            ax.legend(fontsize=7, loc="best")
        if xform is math.exp:
            ax.set_xscale("log")
            ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
            ax.set_xticks([xform(x) for x, _ in cases])
            ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def group(rows, name):
    return [r for r in rows if name in r["group"].split("+")]


def by_key(rows, key):
    out = {}
    for r in rows:
        out.setdefault(r[key], []).append(r)
    return dict(sorted(out.items()))


def stats(vals):
    vals = [v for v in vals if v is not None]
    if not vals:
        return None, None
    return float(np.mean(vals)), float(np.std(vals, ddof=1)) if len(vals) > 1 else 0.0


def errorbar_figure(path, series, xlabel, ylabel, title, logx=False, ref=None):
    fig, ax = plt.subplots(figsize=(4.6, 3.4))
    xs = [x for x, _, _ in series]
    ax.errorbar(xs, [m for _, m, _ in series], yerr=[s for _, _, s in series], fmt="o-", color="tab:blue",
                capsize=4, lw=1.2)
    if ref:
        for val, lab, col in ref:
            ax.axhline(val, color=col, ls="--", lw=1, label=lab)
        ax.legend(fontsize=7)
    if logx:
        ax.set_xscale("log")
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_xticks(xs)
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def pattern_panels(path, rows, labels, title):
    rows = [r for r in rows if r.get("extent")]
    if not rows:
        return False
    fig, axes = plt.subplots(1, len(rows), figsize=(1.9 * len(rows) + 0.4, 3.3), squeeze=False)
    for ax, r, lab in zip(axes[0], rows, labels):
        x0, x1, y0, y1 = r["extent"]
        ax.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], color="0.6", lw=0.6)
        c = r.get("cracks")
        if c is not None:
            segs = {0: [], 1: []}
            for cx, cy, a, ln, t in zip(c["x"], c["y"], c["angle"], c["length"], c["type"]):
                dx, dy = 0.5 * ln * math.cos(a), 0.5 * ln * math.sin(a)
                segs[int(t)].append([(cx - dx, cy - dy), (cx + dx, cy + dy)])
            ax.add_collection(LineCollection(segs[0], colors="black", linewidths=0.6))
            ax.add_collection(LineCollection(segs[1], colors="red", linewidths=0.6))
        pad = 0.03 * max(x1 - x0, y1 - y0)
        ax.set_xlim(x0 - pad, x1 + pad)
        ax.set_ylim(y0 - pad, y1 + pad)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(lab, fontsize=7)
    fig.suptitle(title + " (tensile black, shear red)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def fmt(v, scale=1.0, digits=2):
    return "" if v is None else ("%.*f" % (digits, v / scale))


def pattern_cracks(row):
    return (row.get("cracks_tensile") or 0) + (row.get("cracks_shear") or 0)


def rows_for_fits(ok, include_small):
    """The rows the fits take: without specimens under 10 particles across unless
    include_small; each row's pattern kept for the fits only from 50 cracks on (else
    include_small)."""
    out = []
    for r in ok:
        if is_small(r) and not include_small:
            continue
        r = dict(r)
        if r.get("pattern") and pattern_cracks(r) < MIN_PATTERN_CRACKS and not include_small:
            r["pattern"] = None
        out.append(r)
    return out


def claims(ok, margin, seeds):
    """The five tested claims, decided by study_stats, with Holm's correction over them."""
    ln = lambda r: math.log(r["width_mm"])  # noqa: E731
    size = lambda r: r["particle_size_mm"]  # noqa: E731
    mpa = lambda r: r["peak_stress_pa"] / 1e6  # noqa: E731
    metric = lambda name: (lambda r: r["pattern"][name] if r.get("pattern") else None)  # noqa: E731
    scale_rows, size_rows, shear_rows = group(ok, "scale"), group(ok, "size"), group(ok, "shear")
    series = {
        "a": [(cases_of(scale_rows, ln, mpa), "rises", "UCS", "MPa", "ln(width / mm)", "model width (mm)", math.exp)],
        "b": [(cases_of(size_rows, size, mpa), "rises", "UCS", "MPa", "mm", "particle size (mm)", None)],
        "c": [(cases_of(shear_rows, size, mpa), "rises", "shear strength", "MPa", "mm", "particle size (mm)", None)],
        "e": [(cases_of(size_rows, size, metric("end_fraction")), "rises", "end fraction", "", "mm",
               "particle size (mm)", None),
              (cases_of(size_rows, size, metric("diagonality")), "falls", "diagonality", "", "mm",
               "particle size (mm)", None)],
        "f": [(cases_of(scale_rows, ln, metric("end_fraction")), "constant", "end fraction", "", "ln(width / mm)",
               "model width (mm)", math.exp),
              (cases_of(scale_rows, ln, metric("diagonality")), "constant", "diagonality", "", "ln(width / mm)",
               "model width (mm)", math.exp)],
    }
    names = {"a": "(a) UCS rises with model scale", "b": "(b) UCS rises with particle size",
             "c": "(c) shear strength rises with particle size",
             "e": "(e) diagonal pattern for small particles, spread to top and bottom for large",
             "f": "(f) the failure pattern stays the same across scales"}
    decisions, text, figures = {}, {}, {}
    for k, parts in series.items():
        ds = [study_stats.decide(study_stats.weighted_trend(c), claim, margin) for c, claim, *_ in parts]
        d = ds[0] if len(ds) == 1 else study_stats.combine_all(ds)
        decisions[k] = d
        text[k] = "; ".join("%s (%s): %s" % (what, claim, study_stats.describe(di, unit, x_unit))
                            for (c, claim, what, unit, x_unit, *_), di in zip(parts, ds))
        if d["verdict"] == "not resolved" and math.isfinite(d.get("seeds_needed", math.inf)):
            text[k] += " (%d seeds now)" % seeds
        figures[k] = [(c, di, xlabel, what + (" (%s)" % unit if unit else ""), xform or (lambda x: x))
                      for (c, claim, what, unit, x_unit, xlabel, xform), di in zip(parts, ds)]
    keys = list(decisions)
    kept = study_stats.holm([decisions[k] for k in keys])
    return {"verdicts": decisions, "holm": dict(zip(keys, kept)), "text": text, "figures": figures, "names": names}


def main():
    args = sys.argv[1:]
    include_flagged = "--include-flagged" in args
    include_small = "--include-small" in args
    margin = study_stats.DEFAULT_MARGIN
    if "--margin" in args:
        k = args.index("--margin")
        try:
            margin = float(args[k + 1])
        except (IndexError, ValueError):
            sys.exit("study_report.py: --margin needs a fraction of the mean, e.g. 0.05")
        if not 0 < margin < 1:
            sys.exit("study_report.py: --margin = %s: must be in (0, 1), a fraction of the mean" % args[k + 1])
        del args[k:k + 2]
    args = [a for a in args if a not in ("--include-flagged", "--include-small")]
    if len(args) != 1:
        sys.exit("usage: study_report.py DIR [--include-flagged] [--include-small] [--margin F]")
    folder = args[0]
    study, rows = load(folder)
    seeds = study["seeds"]
    os.makedirs(os.path.join(folder, "tables"), exist_ok=True)
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    # Flagged: warnings other than the small-specimen one (that one is item 2's own filter).
    other_warnings = lambda r: [w for w in r.get("warnings") or [] if SMALL_WARNING not in w]  # noqa: E731
    flagged = [r for r in rows if r["ok"] and other_warnings(r)]
    ok = [r for r in rows if r["ok"] and (include_flagged or not other_warnings(r))]
    failed = [r for r in rows if not r["ok"]]
    for r in ok:
        r["pattern"] = pattern_metrics(r) if r["test"] == "ucs" else None
        t, s = r.get("cracks_tensile") or 0, r.get("cracks_shear") or 0
        r["tensile_share"] = t / (t + s) if t + s > 0 else None

    write_csv(os.path.join(folder, "tables", "all_cases.csv"),
              ["case", "group", "test", "width_mm", "height_mm", "diameter_mm", "particle_size_mm", "seed",
               "status", "n_particles", "peak_mpa", "youngs_gpa", "cracks_tensile", "cracks_shear",
               "end_fraction", "diagonality", "energy_closure_max", "wall_s", "poisson_ratio",
               "youngs_secant_gpa", "poisson_ratio_secant", "youngs_boundary_secant_gpa",
               "poisson_ratio_boundary_secant", "modulus_window_from_mpa", "modulus_window_to_mpa",
               "strain_at_peak", "platen_strain_at_peak", "sigma_ci_cracks_mpa", "sigma_ci_lateral_mpa",
               "sigma_cd_mpa", "sigma_cd_specimen_mpa", "cracks_at_peak", "warnings"],
              [[r["name"], r["group"], r["test"], r["width_mm"], r["height_mm"], r["diameter_mm"],
                r["particle_size_mm"], r["seed"], r.get("status", "missing"), r.get("n_particles"),
                fmt(r.get("peak_stress_pa"), 1e6, 4), fmt(r.get("youngs_modulus_pa"), 1e9, 3),
                r.get("cracks_tensile"), r.get("cracks_shear"),
                fmt((r.get("pattern") or {}).get("end_fraction"), 1, 3),
                fmt((r.get("pattern") or {}).get("diagonality"), 1, 3), r.get("energy_closure_max"),
                fmt(r.get("case_wall_s"), 1, 1), fmt(r.get("poisson_ratio"), 1, 4),
                fmt(r.get("youngs_modulus_secant_pa"), 1e9, 3), fmt(r.get("poisson_ratio_secant"), 1, 4),
                fmt(r.get("youngs_modulus_boundary_secant_pa"), 1e9, 3),
                fmt(r.get("poisson_ratio_boundary_secant"), 1, 4), fmt(r.get("modulus_stress_from_pa"), 1e6, 3),
                fmt(r.get("modulus_stress_to_pa"), 1e6, 3), fmt(r.get("strain_at_peak"), 1, 6),
                fmt(r.get("platen_strain_at_peak"), 1, 6), fmt(r.get("crack_initiation_stress_cracks_pa"), 1e6, 3),
                fmt(r.get("crack_initiation_stress_lateral_pa"), 1e6, 3), fmt(r.get("crack_damage_stress_pa"), 1e6, 3),
                fmt(r.get("crack_damage_stress_specimen_pa"), 1e6, 3), r.get("cracks_at_peak"), "; ".join(r.get("warnings") or [])] for r in rows])

    material = study.get("material", "")
    clumps = study.get("brazilian_clump_fraction", 0) or 0
    material_words = ("the material of `%s`" % os.path.basename(material) if material
                      else "Table 1 of the paper as printed (bpm2d's default material)")
    md = ["# The study of shared/paper/000, run by bpm2d", ""]
    total_case_s = sum(r.get("case_wall_s") or 0 for r in rows)
    # The material as the user would name it: relative when under the current folder.
    shown = os.path.relpath(material) if material else ""
    shown = material if shown.startswith("..") else shown
    flags = ((" --quick" if study["quick"] else "") + (" --material %s" % shown if material else "") +
             (" --clump-fraction %g" % clumps if clumps else ""))
    md += ["`bpm2d study paper --out %s --seeds %d --jobs %d%s` at %s (engine %s)." % (
        folder, seeds, study["jobs"], flags, study["git_sha"], study["engine_version"]),
        "",
        "- **Run time**: %.1f s of wall time for this invocation (%d jobs of %d thread(s) on this machine); "
        "the cases' own test times add up to %.1f s%s." % (
            study["wall_time_s"], study["jobs"], study["threads_per_job"], total_case_s,
            " (some cases were finished by an earlier invocation and skipped)" if any(r["skipped"] for r in rows) else ""),
        "- **Cases**: %d finished, %d failed%s; %d flagged (summary.json warnings), %s." % (
            len([r for r in rows if r["ok"]]), len(failed),
            (": " + ", ".join(r["name"] for r in failed)) if failed else "", len(flagged),
            "kept in the fits (--include-flagged)" if include_flagged else
            "left out of every fit and verdict (section \"Flagged cases\")"),
        "- **Parameters**: %s, platens at %.3g m/s "
        "each, time-step safety factor %.2g, seeds 1..%d." % (material_words, study["velocity_m_s"],
                                                             study["timestep_factor"], seeds),
        ""]
    if study["quick"]:
        md += ["**Quick mode**: smaller specimens (scales 3-12 mm, the size series on 12x24 mm, a 20 mm "
               "Brazilian disc, a 30x40 mm shear box): it checks the chain, not the paper.", ""]
    md += ["## Readings of the paper", "",
           "- *Particle size* is read as the minimum radius Rmin of the uniform radius distribution "
           "(Rmax/Rmin = 1.56): a 54 mm disc at Rmin 0.27 mm then holds ~5,700 discs, against the paper's "
           "5,615. The captions' *mean particle diameter* is the other reading (`--size-meaning mean-diameter`).",
           "- *Shear geometry*: the 75 x 100 mm box with two 37.5 x 20 mm bands removed, top left and bottom "
           "right, leaving a 60 mm ligament; the normal stress (8 MPa) is held on that ligament by a servo wall; "
           "the platens under and over the two halves move at the test speed in opposite directions.",
           "- *Semicircular* in the captions of Figs. 5-6: the text and Figs. 2-3 describe rectangles, so the "
           "UCS models are rectangles W x 2W; the Brazilian calibration is a full disc.",
           ("- *Brazilian*: %g of the disc's discs are rigid clumps of two overlapping discs of the same area, "
            "as the paper's calibration disc had clumps (docs/physics.md \"Clumps\")." % clumps if clumps else
            "- *Brazilian*: a disc of single discs, without the paper's clumps (`--clump-fraction 0.3` adds them)."),
           ""]

    # Brazilian calibration (Table 2)
    bz = group(ok, "brazilian")
    m, s = stats([r["peak_stress_pa"] / 1e6 for r in bz])
    md += ["## Brazilian calibration (Table 2)", ""]
    if m is not None:
        md += ["| | BTS (MPa) |", "|---|---|", "| paper, laboratory | %.1f |" % PAPER_BTS_LAB,
               "| paper, PFC2D | %.1f |" % PAPER_BTS_NUMERICAL,
               "| bpm2d, D = %g mm, %d seeds | %.2f +- %.2f |" % (bz[0]["diameter_mm"], len(bz), m, s), ""]
        if material:
            md += ["With this material bpm2d's disc gives %.2f times the paper's numerical BTS." % (
                m / PAPER_BTS_NUMERICAL), ""]
        else:
            md += ["With Table 1 as printed bpm2d's disc is %.1f times the paper's numerical BTS: the printed "
                   "micro-parameters do not give the paper's calibration (docs/physics-notes.md), so every strength "
                   "below is in absolute terms higher than the paper's; the claims are about trends." % (
                       m / PAPER_BTS_NUMERICAL), ""]
        write_csv(os.path.join(folder, "tables", "brazilian.csv"), ["seed", "bts_mpa", "n_particles"],
                  [[r["seed"], fmt(r["peak_stress_pa"], 1e6, 4), r["n_particles"]] for r in bz])
        pattern_panels(os.path.join(folder, "figures", "pattern_brazilian.png"), bz[:1],
                       ["D %g mm, seed %d" % (bz[0]["diameter_mm"], bz[0]["seed"])], "Brazilian disc")
        md += ["![Brazilian failure pattern](figures/pattern_brazilian.png)", ""]

    def series_section(title, rows_, key, xlabel, fig, csvname, logx, value="peak_stress_pa", label="UCS"):
        groups = by_key(rows_, key)
        table = [[k, len(v), *stats([r[value] / 1e6 for r in v]),
                  stats([r.get("tensile_share") for r in v])[0]] for k, v in groups.items()]
        lines = ["## " + title, "", "| %s | runs | %s mean (MPa) | std (MPa) | tensile share of cracks |" % (
            xlabel, label), "|---|---|---|---|---|"]
        lines += ["| %g | %d | %.2f | %.2f | %s |" % (k, n, mm_, sd, fmt(ts, 1, 3)) for k, n, mm_, sd, ts in table]
        write_csv(os.path.join(folder, "tables", csvname), [key, "runs", "mean_mpa", "std_mpa", "tensile_share"],
                  [[k, n, "%.4f" % a, "%.4f" % b, fmt(c, 1, 4)] for k, n, a, b, c in table])
        if table:
            errorbar_figure(os.path.join(folder, "figures", fig), [(k, a, b) for k, _, a, b, _ in table],
                            xlabel, label + " (MPa)", title, logx=logx)
            lines += ["", "![%s](figures/%s)" % (title, fig), ""]
        return lines, groups

    scale_rows = group(ok, "scale")
    lines, scale_groups = series_section("UCS against model scale (Fig. 8)", scale_rows, "width_mm",
                                         "model width (mm)", "fig8_ucs_vs_scale.png", "ucs_scale.csv", True)
    md += lines

    size_rows = group(ok, "size")
    lines, size_groups = series_section("UCS against particle size (Fig. 9)", size_rows, "particle_size_mm",
                                        "particle size (mm)", "fig9_ucs_vs_particle_size.png", "ucs_size.csv", False)
    md += lines

    shear_rows = group(ok, "shear")
    lines, shear_groups = series_section("Shear strength against particle size (Fig. 10)", shear_rows,
                                         "particle_size_mm", "particle size (mm)", "fig10_shear_vs_particle_size.png",
                                         "shear_size.csv", False, label="shear strength")
    md += lines

    # The shear servo (issue #37 item 4): how far the normal stress strayed from its target.
    servo = [(r["name"], r.get("normal_stress_max_deviation")) for r in shear_rows]
    servo = [(n, d) for n, d in servo if d is not None]
    if servo:
        off = [(n, d) for n, d in servo if d > SERVO_FLAG]
        md += ["### The shear servo", "",
               "Largest deviation of the normal stress from its target over each direct-shear run (summary.json "
               "`normal_stress_max_deviation`); above %g%% a case is flagged here (its shear strength was read "
               "under a normal stress that was not the paper's)." % (100 * SERVO_FLAG), "",
               "| case | largest deviation |", "|---|---|"]
        md += ["| %s | %.2f%%%s |" % (n, 100 * d, " **flagged**" if d > SERVO_FLAG else "") for n, d in servo]
        md += ["", "%d of %d shear runs above %g%%." % (len(off), len(servo), 100 * SERVO_FLAG), ""]

    # (d) tensile cracks dominate everywhere
    shares = [(r["name"], r["tensile_share"]) for r in ok if r.get("tensile_share") is not None]
    if shares:
        worst = min(shares, key=lambda p: p[1])
        v = "confirmed" if worst[1] > 0.5 else "refuted"
        d_verdict = ("(d) tensile cracks dominate in every model", v,
                     "tensile share of cracks %.3f at the lowest (%s), over %d runs; every run is inspected, "
                     "no test: outside Holm's correction" % (worst[1], worst[0], len(shares)))
    else:
        d_verdict = ("(d) tensile cracks dominate in every model", "not resolved", "no run with cracks")
    names = [r["name"].replace("_s1", "") for r in ok if r["seed"] == 1]
    fig, ax = plt.subplots(figsize=(max(4.5, 0.32 * len(names)), 3.4))
    first = [r for r in ok if r["seed"] == 1]
    ax.bar(range(len(first)), [r.get("cracks_tensile") or 0 for r in first], color="black", label="tensile")
    ax.bar(range(len(first)), [r.get("cracks_shear") or 0 for r in first],
           bottom=[r.get("cracks_tensile") or 0 for r in first], color="red", label="shear")
    ax.set_xticks(range(len(first)))
    ax.set_xticklabels(names, rotation=90, fontsize=6)
    ax.set_yscale("log")
    ax.set_ylabel("cracks (seed 1)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "figures", "cracks_tensile_vs_shear.png"), dpi=90)
    plt.close(fig)
    md += ["## Tensile against shear cracks", "", "![cracks](figures/cracks_tensile_vs_shear.png)", ""]

    # Failure patterns (Figs. 2-7) and claims (e), (f)
    md += ["## Failure patterns (Figs. 2-7)", "",
           "Measured on each UCS run's cracks: *end fraction*, the share of cracks in the top and bottom "
           "fifths of the height (0.4 when spread evenly), and *diagonality*, |sin 2 theta| (1 - l2/l1) of the "
           "principal axes of the crack cloud (theta from the horizontal): towards 1 for one inclined band, "
           "near 0 for cracks spread out or along the axis.", ""]
    for title, rows_, key, fig in (("model scale", scale_rows, "width_mm", "patterns_scale.png"),
                                   ("particle size", size_rows, "particle_size_mm", "patterns_size.png")):
        first = sorted([r for r in rows_ if r["seed"] == 1], key=lambda r: r[key])
        if pattern_panels(os.path.join(folder, "figures", fig), first,
                          ["%g mm" % r[key] for r in first], "UCS, by " + title + ", seed 1"):
            md += ["![patterns by %s](figures/%s)" % (title, fig), ""]
        md += ["| %s | end fraction | diagonality |" % key, "|---|---|---|"]
        for k, v_ in by_key(rows_, key).items():
            pm = [r["pattern"] for r in v_ if r.get("pattern")]
            if pm:
                md.append("| %g | %.3f +- %.3f | %.3f +- %.3f |" % (
                    k, *stats([p["end_fraction"] for p in pm]), *stats([p["diagonality"] for p in pm])))
        md.append("")
    first = sorted([r for r in shear_rows if r["seed"] == 1], key=lambda r: r["particle_size_mm"])
    if pattern_panels(os.path.join(folder, "figures", "patterns_shear.png"), first,
                      ["%g mm" % r["particle_size_mm"] for r in first], "direct shear, seed 1"):
        md += ["![shear patterns](figures/patterns_shear.png)", ""]

    default = claims(rows_for_fits(ok, False), margin, seeds)
    with_small = claims(rows_for_fits(ok, True), margin, seeds)
    shown = with_small if include_small else default
    for letter, parts in shown["figures"].items():
        claim_figure(os.path.join(folder, "figures", "claim_%s.png" % letter), parts,
                     "%s: %s (Holm: %s)" % (shown["names"][letter], shown["verdicts"][letter]["verdict"],
                                            shown["holm"][letter]))
    verdicts = [(shown["names"][k], shown["verdicts"][k]["verdict"], shown["holm"][k], shown["text"][k])
                for k in "abc"] + [(d_verdict[0], d_verdict[1], d_verdict[1], d_verdict[2])] + \
               [(shown["names"][k], shown["verdicts"][k]["verdict"], shown["holm"][k], shown["text"][k]) for k in "ef"]
    other = default if include_small else with_small
    md_v = ["## Verdicts on the paper's claims", "",
            "By the rule of docs/study/README.md (\"Verdict rule\", written before these runs): a weighted "
            "least-squares line through every seed's value (weights from each case's variance), its slope's 95%% "
            "interval, and two one-sided tests that the change over the studied range lies within +-%g%% of the "
            "mean over it. A claim of change is *confirmed* when the interval lies on its side of zero, *refuted* "
            "when it lies on the other or the change is shown within the margin; a claim of no change is "
            "confirmed by the equivalence test and refuted by the slope test. Holm's correction over claims "
            "(a), (b), (c), (e), (f) keeps a decision only where its p passes its step. %s" % (
                100 * margin, "Specimens under 10 particles across and the patterns of runs with fewer than %d cracks "
                "are %s." % (MIN_PATTERN_CRACKS, "in these fits (--include-small)" if include_small else
                             "left out of these fits (the other view is below)")), "",
            "| claim | verdict | with Holm's correction | measured |", "|---|---|---|---|"]
    md_v += ["| %s | **%s** | %s | %s |" % (c, v, h, t) for c, v, h, t in verdicts]
    md_v += ["", "Figures with every seed, the fit and its band: " + ", ".join(
        "[%s](figures/claim_%s.png)" % (k, k) for k in shown["figures"]) + ".", "",
        "%s:" % ("Without the small specimens and few-crack patterns (the default view)" if include_small else
                 "With the small specimens and few-crack patterns (--include-small)"), "",
        "| claim | verdict | with Holm's correction | measured |", "|---|---|---|---|"]
    md_v += ["| %s | %s | %s | %s |" % (other["names"][k], other["verdicts"][k]["verdict"], other["holm"][k],
                                         other["text"][k]) for k in "abcef"]
    # Split halves (issue #37 item 3): the same rule on the odd and on the even seeds.
    halves = [claims(rows_for_fits([r for r in ok if r["seed"] % 2 == h], include_small), margin, seeds)
              for h in (1, 0)]
    md_v += ["", "Split halves: the same rule on the odd seeds and on the even seeds alone (each with half the "
             "seeds; a half that cannot decide reads not resolved).", "",
             "| claim | odd seeds | even seeds | all seeds | agree |", "|---|---|---|---|---|"]
    flips = []
    for k in "abcef":
        a, b = halves[0]["verdicts"][k]["verdict"], halves[1]["verdicts"][k]["verdict"]
        # Halves disagree when one confirms what the other refutes; one deciding where the
        # other has too few seeds is a difference of power, not of verdict.
        clash = {a, b} == {"confirmed", "refuted"}
        if clash:
            flips.append(k)
        md_v.append("| %s | %s | %s | %s | %s |" % (shown["names"][k], a, b, shown["verdicts"][k]["verdict"],
                                                   "no: the halves contradict" if clash else
                                                   "yes" if a == b else "yes (one half undecided)"))
    split = {"odd": {k: halves[0]["verdicts"][k]["verdict"] for k in "abcef"},
             "even": {k: halves[1]["verdicts"][k]["verdict"] for k in "abcef"}, "contradictions": flips}
    if flips:
        md_v += ["", "The halves contradict each other on %s: each half's slope interval excludes zero on opposite "
                 "sides, so the trend is within the seed-to-seed scatter of the cases' means; such a verdict "
                 "needs more seeds before it is trusted." % ", ".join("(%s)" % k for k in flips)]
    left_out = [r["name"] for r in ok if is_small(r)]
    few = [r["name"] for r in ok if r.get("pattern") and pattern_cracks(r) < MIN_PATTERN_CRACKS]
    md_v += ["", "Specimens under 10 particles across: %s. UCS runs with fewer than %d cracks (their patterns): %s." % (
        ", ".join(left_out) or "none", MIN_PATTERN_CRACKS, ", ".join(few) or "none"), ""]
    idx = md.index("## Readings of the paper")
    md = md[:idx] + md_v + md[idx:]
    if flagged:
        md += ["## Flagged cases", "", "%s; their warnings:" % (
            "Kept in the fits above" if include_flagged else "Left out of the fits and verdicts above"), ""]
        md += ["- %s: %s" % (r["name"], "; ".join(r["warnings"])) for r in flagged] + [""]
    if failed:
        md += ["## Failed cases", ""] + ["- %s: %s" % (r["name"], r.get("stop_reason") or r.get("error") or
                                                     "exit %s" % r["exit_code"]) for r in failed] + [""]
    with open(os.path.join(folder, "report.md.tmp"), "w") as f:
        f.write("\n".join(md) + "\n")
    os.replace(os.path.join(folder, "report.md.tmp"), os.path.join(folder, "report.md"))
    with open(os.path.join(folder, "split_halves.json"), "w") as f:
        json.dump(split, f, indent=1)
    with open(os.path.join(folder, "verdicts.json"), "w") as f:
        json.dump([{"claim": c, "verdict": v, "holm": h, "measured": t} for c, v, h, t in verdicts], f, indent=1)
    print("\n".join("%s: %s (Holm: %s; %s)" % x for x in verdicts))


if __name__ == "__main__":
    main()
