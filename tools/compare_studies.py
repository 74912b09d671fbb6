"""The study under two materials side by side (issue #15 item 3): the printed Table 1 and
the material calibrated to the paper's Table 2. Reads two study folders as
`bpm2d study paper` and study_report.py leave them (verdicts.json, study.json,
tables/all_cases.csv), the calibration folder of `bpm2d calibrate` (calibration.json,
calibrated_material.toml) and, when given, the pooled biaxial envelopes that
bench/biaxial_envelope.py --json writes; prints a Markdown section.

    /usr/bin/python3 tools/compare_studies.py TABLE1_STUDY CALIBRATED_STUDY --calibration DIR \\
        [--envelope-a JSON|MD] [--envelope-b JSON|MD] [--title-b NAME]
"""
import csv
import json
import math
import os
import sys


def option(args, name):
    return args[args.index(name) + 1] if name in args else None


def rows_of(folder):
    with open(os.path.join(folder, "tables", "all_cases.csv")) as f:
        return [r for r in csv.DictReader(f) if r["status"] == "completed"]


def stats(vals):
    vals = [float(v) for v in vals if v not in ("", None) and math.isfinite(float(v))]
    if not vals:
        return None, None, 0
    m = sum(vals) / len(vals)
    sd = math.sqrt(sum((v - m) ** 2 for v in vals) / (len(vals) - 1)) if len(vals) > 1 else 0.0
    return m, sd, len(vals)


def cell(vals, digits=2):
    m, sd, n = stats(vals)
    return "n/a" if m is None else "%.*f +- %.*f (%d)" % (digits, m, digits, sd, n)


def properties(folder, study):
    rows = rows_of(folder)
    bz = [r for r in rows if r["test"] == "brazilian"]
    big = [r for r in rows if r["test"] == "ucs" and float(r["width_mm"]) == 54 and float(r["particle_size_mm"]) == 0.27]
    clumps = study.get("brazilian_clump_fraction", 0) or 0
    bts = cell([r["peak_mpa"] for r in bz]) + (", %g of the discs clumps" % clumps if clumps else ", no clumps")
    out = {"BTS (MPa), 54 mm disc": bts,
           "UCS (MPa), 54 x 108 mm, Rmin 0.27 mm": cell([r["peak_mpa"] for r in big]),
           "E (GPa), same": cell([r["youngs_gpa"] for r in big], 3),
           "nu, same": cell([r.get("poisson_ratio", "") for r in big], 3).replace("n/a", "not recorded")}
    m_ucs, m_bts = stats([r["peak_mpa"] for r in big])[0], stats([r["peak_mpa"] for r in bz])[0]
    out["UCS / BTS"] = "%.2f" % (m_ucs / m_bts) if m_ucs and m_bts else "n/a"
    return out


def envelope(path):
    if not path:
        return "not run"
    if path.endswith(".md"):  # bench/biaxial_envelope.py's table: its "all seeds" row
        for line in open(path):
            if line.startswith("| all seeds |"):
                f = [x.strip() for x in line.strip().strip("|").split("|")]
                e = {"points": int(f[1]), "cohesion_pa": float(f[2]) * 1e6, "friction_angle_deg": float(f[3]),
                     "sigma_c_pa": float(f[4]) * 1e6}
                break
        else:
            return "no pooled fit in " + path
    else:
        e = json.load(open(path))
    return "c %.2f MPa, phi %.1f deg (sigma_c %.1f MPa, %d points)" % (
        e["cohesion_pa"] / 1e6, e["friction_angle_deg"], e["sigma_c_pa"] / 1e6, e["points"])


def main():
    args = sys.argv[1:]
    a, b, cal = args[0], args[1], option(args, "--calibration")
    sa, sb = (json.load(open(os.path.join(f, "study.json"))) for f in (a, b))
    va, vb = (json.load(open(os.path.join(f, "verdicts.json"))) for f in (a, b))
    pa, pb = properties(a, sa), properties(b, sb)
    calib = json.load(open(os.path.join(cal, "calibration.json")))
    last = calib["iterations"][-1]
    lines = ["## The study on the paper's calibration (Table 2)", "",
             "Table 1 as printed gives a 54 mm Brazilian disc about six times stronger than the paper's "
             "3.6 MPa. `bpm2d calibrate` moved the bond strengths (tensile and shear together, their ratio "
             "and spread kept), keeping Table 1's stiffnesses and ratios, until the clumped 54 mm disc "
             "(30% clumps, as the paper's) broke at the paper's BTS; the study was then run again with "
             "that material (`specimens/materials/table2_calibrated.toml`).", "",
             "**Calibration**: %s after %d iteration(s), %d test runs made (%d reused) in %.0f s of wall time (the packings, made once before them, apart); "
             "the final iteration measured BTS %.3f +- %.3f MPa (seed mean +- standard error, %d seeds) "
             "against the target 3.6 MPa. Calibrated strengths: sigma_c %.3f MPa, tau_c %.3f MPa." % (
                 calib["outcome"], len(calib["iterations"]), calib["runs_made"], calib["runs_reused"],
                 calib["wall_time_s"], last["bts_mpa"], last["bts_se"] or float("nan"),
                 calib.get("seeds", 3), last["pb_tensile_mean_pa"] / 1e6, last["pb_shear_mean_pa"] / 1e6), "",
             "| property (mean +- std (runs)) | Table 1 as printed | calibrated to Table 2 |", "|---|---|---|"]
    lines += ["| %s | %s | %s |" % (k, pa[k], pb[k]) for k in pa]
    lines += ["| biaxial envelope, 25 x 50 mm, 3 seeds | %s | %s |" % (
        envelope(option(args, "--envelope-a")), envelope(option(args, "--envelope-b"))),
        "| seeds, cases, wall time of the study | %d, %d, %.0f s | %d, %d, %.0f s |" % (
            sa["seeds"], len(sa["cases"]), sa["wall_time_s"], sb["seeds"], len(sb["cases"]), sb["wall_time_s"]),
        "", "| claim | Table 1 as printed | calibrated to Table 2 |", "|---|---|---|"]
    by_claim = {v["claim"]: v for v in vb}
    for v in va:
        w = by_claim.get(v["claim"], {"verdict": "n/a", "measured": ""})
        lines.append("| %s | **%s**: %s | **%s**: %s |" % (v["claim"], v["verdict"], v["measured"], w["verdict"],
                                                         w["measured"]))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
