#!/usr/bin/env python3
"""Issue #36's side-by-side table from the runs of bench/flatjoint/side_by_side.sh: per
material the seed mean +- standard deviation (runs) of BTS (54 mm), UCS, E, nu and
sigma_ci (54 x 108 mm; the gauge tangents at 50% of the peak, sigma_ci from the crack
count), UCS/BTS (of the means, its scatter by the two relative spreads in quadrature),
and the Mohr-Coulomb envelope sigma_1 = sigma_c + k sigma_3 fitted by least squares over
all points (12 at 0/2/5/10 MPa, 3 seeds) with the seed-to-seed spread of the per-seed
fits. Writes OUT/side_by_side.md and OUT/side_by_side.json.

    /usr/bin/python3 bench/flatjoint/side_by_side.py OUT MATERIAL...
"""
import glob
import json
import math
import os
import statistics as st
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import biaxial_envelope  # noqa: E402  (bench/biaxial_envelope.py: the envelope fit)


def summaries(pattern):
    out = []
    for f in sorted(glob.glob(pattern)):
        s = json.load(open(f))
        if s.get("status") == "completed":
            out.append(s)
    return out


def stat(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    if not values:
        return None
    return {"mean": st.mean(values), "std": st.stdev(values) if len(values) > 1 else float("nan"), "n": len(values),
            "values": values}


def fit(points):
    """The Mohr-Coulomb fit of bench/biaxial_envelope.py, as a dict."""
    c, phi, sc, k, _ = biaxial_envelope.fit(points)
    return {"cohesion_mpa": c, "friction_angle_deg": phi, "sigma_c_mpa": sc, "k": k}


def material_row(root, mat):
    ucs = summaries(os.path.join(root, mat, "ucs_s*", "summary.json"))
    bts = summaries(os.path.join(root, mat, "bts_s*", "summary.json"))
    row = {
        "bts_mpa": stat([s["tensile_strength_pa"] / 1e6 for s in bts]),
        "ucs_mpa": stat([s["peak_stress_pa"] / 1e6 for s in ucs]),
        "e_gpa": stat([s.get("youngs_modulus_pa", float("nan")) / 1e9 for s in ucs]),
        "nu": stat([s.get("poisson_ratio") for s in ucs]),
        "sigma_ci_mpa": stat([(s.get("crack_initiation_stress_cracks_pa") or float("nan")) / 1e6 for s in ucs]),
        "warnings": sum(len(s.get("warnings", [])) for s in ucs + bts),
        "seeds": sorted({s["seed"] for s in ucs + bts}),
    }
    if row["ucs_mpa"] and row["bts_mpa"]:
        u, b = row["ucs_mpa"], row["bts_mpa"]
        r = u["mean"] / b["mean"]
        row["ucs_over_bts"] = {"mean": r, "std": r * math.hypot(u["std"] / u["mean"], b["std"] / b["mean"])}
    points, per_seed = [], []
    for seed_dir in sorted(glob.glob(os.path.join(root, mat, "biaxial", "seed_*"))):
        pts = [(s["confining_stress_pa"] / 1e6, s["peak_stress_pa"] / 1e6)
               for s in summaries(os.path.join(seed_dir, "sigma3_*", "summary.json"))]
        points += pts
        if len({p[0] for p in pts}) >= 2:
            per_seed.append(fit(pts))
    if len({p[0] for p in points}) >= 2:
        row["envelope"] = fit(points)
        row["envelope"]["points"] = len(points)
        for key in ("cohesion_mpa", "friction_angle_deg", "sigma_c_mpa"):
            s = stat([f[key] for f in per_seed])
            row["envelope"][key + "_seed_std"] = s["std"] if s else float("nan")
    return row


def pm(s, digits=3):
    if not s:
        return "-"
    if "n" in s:
        return "%.*g +- %.2g (%d)" % (digits, s["mean"], s["std"], s["n"])
    return "%.*g +- %.2g" % (digits, s["mean"], s["std"])


def main():
    root, materials = sys.argv[1], sys.argv[2:]
    rows = {m: material_row(root, m) for m in materials}
    lines = ["| property: mean +- std (runs) | " + " | ".join(materials) + " |",
             "|---|" + "---|" * len(materials)]
    def line(label, fn):
        lines.append("| " + label + " | " + " | ".join(fn(rows[m]) for m in materials) + " |")
    line("BTS (MPa), 54 mm disc", lambda r: pm(r["bts_mpa"]))
    line("UCS (MPa), 54 x 108 mm, Rmin 0.27 mm", lambda r: pm(r["ucs_mpa"]))
    line("UCS / BTS", lambda r: pm(r.get("ucs_over_bts")))
    line("E (GPa), gauge tangent at 50% of the peak", lambda r: pm(r["e_gpa"]))
    line("nu, same", lambda r: pm(r["nu"]))
    line("sigma_ci (MPa), from the crack count", lambda r: pm(r["sigma_ci_mpa"]))
    env = lambda r, k, d: ("%.*g +- %.2g" % (d, r["envelope"][k], r["envelope"][k + "_seed_std"])) if "envelope" in r else "-"
    line("friction angle (deg), envelope 25 x 50 mm, 0/2/5/10 MPa, 3 seeds (pooled fit +- seed std)",
         lambda r: env(r, "friction_angle_deg", 3))
    line("cohesion (MPa), same", lambda r: env(r, "cohesion_mpa", 3))
    line("sigma_c of the envelope (MPa), same", lambda r: env(r, "sigma_c_mpa", 3))
    line("runs with warnings", lambda r: str(r["warnings"]))
    line("seeds", lambda r: " ".join(map(str, r["seeds"])))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(root, "side_by_side.md"), "w") as fh:
        fh.write(text)
    with open(os.path.join(root, "side_by_side.json"), "w") as fh:
        json.dump(rows, fh, indent=1)
    print(text)


if __name__ == "__main__":
    main()
