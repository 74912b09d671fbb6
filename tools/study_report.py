#!/usr/bin/env python3
"""The report of `bpm2d study paper` (Debian's /usr/bin/python3: numpy, h5py, matplotlib).

    study_report.py DIR [--include-flagged]

Reads DIR/study.json and every DIR/cases/<case>/{summary.json,run.h5}; writes
DIR/report.md, DIR/tables/*.csv and DIR/figures/*.png: the counterparts of the paper's
Figs. 8-10 with error bars (mean +- one standard deviation over seeds), failure-pattern
panels like Figs. 2-7 (tensile cracks black, shear red), tensile against shear crack
counts, and a measured verdict on each of the paper's claims (a)-(f).

A case whose summary.json carries warnings (docs/physics.md "Moduli and crack
thresholds": energy closure, no failure, nu outside (0, 1), a specimen under 10 particles
across, ...) is flagged: listed with its warnings and left out of every fit and verdict,
unless --include-flagged.
"""
import csv
import json
import math
import os
import sys

import h5py
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

PAPER_BTS_NUMERICAL, PAPER_BTS_LAB = 3.6, 3.2  # MPa, the paper's Table 2

# Two-sided 95% Student t critical values by degrees of freedom (beyond 30: 1.96).
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262,
       10: 2.228, 11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110,
       18: 2.101, 19: 2.093, 20: 2.086, 22: 2.074, 24: 2.064, 26: 2.056, 28: 2.048, 30: 2.042}


def t95(df):
    if df <= 0:
        return math.inf
    keys = [k for k in sorted(T95) if k <= df]
    return T95[keys[-1]] if df <= 30 else 1.96


# The summary fields a case row carries (those before 0.3 lack the gauge's: left empty).
MEASURED = ("status", "peak_stress_pa", "cracks_tensile", "cracks_shear", "n_particles", "youngs_modulus_pa",
            "poisson_ratio", "wall_time_s", "steps", "energy_closure_max", "stop_reason",
            "youngs_modulus_secant_pa", "poisson_ratio_secant", "youngs_modulus_boundary_secant_pa",
            "poisson_ratio_boundary_secant", "modulus_stress_from_pa", "modulus_stress_to_pa",
            "strain_at_peak", "platen_strain_at_peak", "crack_initiation_stress_cracks_pa",
            "crack_initiation_stress_lateral_pa", "crack_damage_stress_pa", "crack_damage_stress_specimen_pa",
            "cracks_at_peak", "youngs_modulus_platen_stress_pa")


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


def trend(xs, ys):
    """OLS slope of ys on xs with its 95% interval (t, n-2 dof)."""
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    n = len(xs)
    if n < 3 or np.ptp(xs) == 0:
        return None
    b, a = np.polyfit(xs, ys, 1)
    resid = ys - (a + b * xs)
    s2 = float(resid @ resid) / (n - 2)
    se = math.sqrt(s2 / float(((xs - xs.mean()) ** 2).sum()))
    h = t95(n - 2) * se
    return {"slope": float(b), "lo": float(b - h), "hi": float(b + h), "n": n}


def rising_verdict(tr, seeds, what):
    if tr is None:
        return "not resolved at %d seeds" % seeds, "too few finished cases for a trend"
    txt = "slope %.3g (95%% interval %.3g to %.3g, %d runs)" % (tr["slope"], tr["lo"], tr["hi"], tr["n"])
    if tr["lo"] > 0:
        return "confirmed", txt
    if tr["hi"] < 0:
        return "refuted", txt + ": %s falls" % what
    return "not resolved at %d seeds" % seeds, txt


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


def main():
    args = sys.argv[1:]
    include_flagged = "--include-flagged" in args
    args = [a for a in args if a != "--include-flagged"]
    if len(args) != 1:
        sys.exit("usage: study_report.py DIR [--include-flagged]")
    folder = args[0]
    study, rows = load(folder)
    seeds = study["seeds"]
    os.makedirs(os.path.join(folder, "tables"), exist_ok=True)
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    flagged = [r for r in rows if r["ok"] and r.get("warnings")]
    ok = [r for r in rows if r["ok"] and (include_flagged or not r.get("warnings"))]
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

    verdicts = []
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
    tr = trend([math.log(r["width_mm"]) for r in scale_rows], [r["peak_stress_pa"] / 1e6 for r in scale_rows])
    v, txt = rising_verdict(tr, seeds, "UCS")
    verdicts.append(("(a) UCS rises with model scale", v, "UCS (MPa) against ln(width): " + txt))

    size_rows = group(ok, "size")
    lines, size_groups = series_section("UCS against particle size (Fig. 9)", size_rows, "particle_size_mm",
                                        "particle size (mm)", "fig9_ucs_vs_particle_size.png", "ucs_size.csv", False)
    md += lines
    tr = trend([r["particle_size_mm"] for r in size_rows], [r["peak_stress_pa"] / 1e6 for r in size_rows])
    v, txt = rising_verdict(tr, seeds, "UCS")
    verdicts.append(("(b) UCS rises with particle size", v, "UCS (MPa) against particle size (mm): " + txt))

    shear_rows = group(ok, "shear")
    lines, shear_groups = series_section("Shear strength against particle size (Fig. 10)", shear_rows,
                                         "particle_size_mm", "particle size (mm)", "fig10_shear_vs_particle_size.png",
                                         "shear_size.csv", False, label="shear strength")
    md += lines
    tr = trend([r["particle_size_mm"] for r in shear_rows], [r["peak_stress_pa"] / 1e6 for r in shear_rows])
    v, txt = rising_verdict(tr, seeds, "shear strength")
    verdicts.append(("(c) shear strength rises with particle size", v,
                     "shear strength (MPa) against particle size (mm): " + txt))

    # (d) tensile cracks dominate everywhere
    shares = [(r["name"], r["tensile_share"]) for r in ok if r.get("tensile_share") is not None]
    if shares:
        worst = min(shares, key=lambda p: p[1])
        v = "confirmed" if worst[1] > 0.5 else "refuted"
        verdicts.append(("(d) tensile cracks dominate in every model", v,
                         "tensile share of cracks %.3f at the lowest (%s), over %d runs" % (worst[1], worst[0],
                                                                                            len(shares))))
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

    pe = [(r["particle_size_mm"], r["pattern"]) for r in size_rows if r.get("pattern")]
    t_end = trend([p for p, _ in pe], [m_["end_fraction"] for _, m_ in pe])
    t_diag = trend([p for p, _ in pe], [m_["diagonality"] for _, m_ in pe])
    if t_end and t_diag:
        if t_end["lo"] > 0 and t_diag["hi"] < 0:
            v = "confirmed"
        elif t_end["hi"] < 0 or t_diag["lo"] > 0:
            v = "refuted"
        else:
            v = "not resolved at %d seeds" % seeds
        txt = "against particle size: end fraction slope %.3g /mm (%.3g to %.3g), diagonality slope %.3g /mm " \
              "(%.3g to %.3g)" % (t_end["slope"], t_end["lo"], t_end["hi"], t_diag["slope"], t_diag["lo"], t_diag["hi"])
        counts = by_key([r for r in size_rows if r.get("pattern")], "particle_size_mm")
        if counts:
            lo_k, hi_k = min(counts), max(counts)
            mean_cracks = lambda k: np.mean([(r.get("cracks_tensile") or 0) + (r.get("cracks_shear") or 0)
                                             for r in counts[k]])
            txt += "; mean cracks %.0f at %g mm and %.0f at %g mm (a cloud of few cracks reads as more elongated)" % (
                mean_cracks(lo_k), lo_k, mean_cracks(hi_k), hi_k)
    else:
        v, txt = "not resolved at %d seeds" % seeds, "too few cracked UCS runs in the size series"
    verdicts.append(("(e) diagonal pattern for small particles, spread to top and bottom for large", v, txt))

    ps = [(math.log(r["width_mm"]), r["pattern"]) for r in scale_rows if r.get("pattern")]
    t_end = trend([p for p, _ in ps], [m_["end_fraction"] for _, m_ in ps])
    t_diag = trend([p for p, _ in ps], [m_["diagonality"] for _, m_ in ps])
    if t_end and t_diag:
        significant = [t for t in (t_end, t_diag) if t["lo"] > 0 or t["hi"] < 0]
        # "The same" needs both trends absent and tight: under 0.1 per e-fold of scale.
        tight = all(max(abs(t["lo"]), abs(t["hi"])) < 0.1 for t in (t_end, t_diag))
        v = "refuted" if significant else ("confirmed" if tight else "not resolved at %d seeds" % seeds)
        txt = "against ln(width): end fraction slope %.3g (%.3g to %.3g), diagonality slope %.3g (%.3g to %.3g)" % (
            t_end["slope"], t_end["lo"], t_end["hi"], t_diag["slope"], t_diag["lo"], t_diag["hi"])
    else:
        v, txt = "not resolved at %d seeds" % seeds, "too few cracked UCS runs in the scale series"
    verdicts.append(("(f) the failure pattern stays the same across scales", v, txt))

    md_v = ["## Verdicts on the paper's claims", "",
            "Trends are ordinary least-squares slopes over every run (each seed a point) with their 95% "
            "intervals: *confirmed* when the interval lies on the claimed side of zero, *refuted* when it lies "
            "on the other, otherwise *not resolved* at this many seeds.", "",
            "| claim | verdict | measured |", "|---|---|---|"]
    md_v += ["| %s | **%s** | %s |" % (c, v, t) for c, v, t in verdicts]
    md_v.append("")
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
    with open(os.path.join(folder, "verdicts.json"), "w") as f:
        json.dump([{"claim": c, "verdict": v, "measured": t} for c, v, t in verdicts], f, indent=1)
    print("\n".join("%s: %s (%s)" % x for x in verdicts))


if __name__ == "__main__":
    main()
