#!/usr/bin/env python3
"""Tabulates bench/precision_compare.sh's runs: for each test and result, the default
(float slots) and reference (double) builds' mean, standard deviation and standard error
over the seeds, the difference of the means in standard errors (Welch's t) and the ratio
of the spreads. Writes OUTDIR/precision.md and prints it. Needs numpy (/usr/bin/python3).
"""
import glob
import json
import os
import sys

import numpy as np

FIELDS = {
    "ucs_12x24": [("ucs_pa", "UCS", 1e-6, "MPa"), ("youngs_modulus_pa", "E", 1e-9, "GPa"),
                  ("poisson_ratio", "nu", 1, ""), ("cracks", "cracks", 1, ""),
                  ("energy_closure_max", "energy closure (max)", 1, ""), ("steps", "steps", 1, "")],
    "brazilian_54": [("tensile_strength_pa", "BTS", 1e-6, "MPa"), ("cracks", "cracks", 1, ""),
                     ("energy_closure_max", "energy closure (max)", 1, ""), ("steps", "steps", 1, "")],
}


def load(folder):
    rows = {}
    for path in sorted(glob.glob(os.path.join(folder, "seed*", "summary.json"))):
        d = json.load(open(path))
        if d.get("status") != "completed":
            continue
        d["cracks"] = d.get("cracks_tensile", 0) + d.get("cracks_shear", 0)
        rows[int(os.path.basename(os.path.dirname(path))[4:])] = d
    return rows


def main(out):
    lines = ["# Mixed precision against the reference build", "",
             "`bash bench/precision_compare.sh DEFAULT REFERENCE SEEDS OUTDIR` (then this report).",
             "default: force slots, net forces, bond strengths and rebuild references stored in float;",
             "reference: `-DBPM_REFERENCE_PRECISION=ON`, all in double. Same seeds, same scene.",
             "t: (mean default - mean reference) / sqrt(se_d^2 + se_r^2); |t| < 2: equal within their standard errors.", ""]
    for test, fields in FIELDS.items():
        d, r = load(os.path.join(out, test, "default")), load(os.path.join(out, test, "reference"))
        seeds = sorted(set(d) & set(r))
        if not seeds:
            continue
        every = sorted(int(os.path.basename(p)[4:]) for p in glob.glob(os.path.join(out, test, "*", "seed*")))
        left_out = sorted(set(every) - set(seeds))
        lines += [f"## {test} ({len(seeds)} seeds" + (f"; left out, not completed in one build: {left_out}" if left_out else "")
                  + ")", "",
                  "| result | default mean | sd | se | reference mean | sd | se | t | sd ratio |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for key, name, scale, unit in fields:
            a = np.array([d[s][key] for s in seeds if key in d[s]], float) * scale
            b = np.array([r[s][key] for s in seeds if key in r[s]], float) * scale
            if len(a) < 2 or len(b) < 2:
                continue
            sa, sb = a.std(ddof=1), b.std(ddof=1)
            ea, eb = sa / np.sqrt(len(a)), sb / np.sqrt(len(b))
            t = (a.mean() - b.mean()) / np.hypot(ea, eb) if np.hypot(ea, eb) > 0 else 0.0
            u = f" {unit}" if unit else ""
            lines.append(f"| {name}{u} | {a.mean():.4g} | {sa:.3g} | {ea:.3g} | {b.mean():.4g} | {sb:.3g} | {eb:.3g} | "
                         f"{t:+.2f} | {sa / sb if sb > 0 else float('nan'):.2f} |")
        same = sum(1 for s in seeds if d[s].get("genesis_steps") == r[s].get("genesis_steps"))
        lines += ["", f"Genesis took the same number of steps in both builds for {same} of {len(seeds)} seeds "
                      "(the packings part during genesis: the comparison is of two sets of packings).", ""]
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, "precision.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main(sys.argv[1])
