#!/usr/bin/env python3
"""The gauge validation table of issue #34 (bench/gauge/run_gauge_validation.sh).

    gauge_report.py OUT

For each material and size: the walled UCS's gauge E and nu (tangents at 50% of the
peak), the gauge secants (25-50%), the boundary secants (platen strain and side bands,
the figures before 0.3), and the periodic cell's gauge and cell values, as seed mean +-
standard deviation; then the issue's checks. The walled and periodic values are also
compared over the same stress range: the periodic history's gauge tangents over each
walled case's own window (40-60% of the walled peak), from run.h5.
Writes OUT/gauge_validation.md and .json (Debian's /usr/bin/python3: numpy, h5py).
"""
import glob
import json
import os
import sys

import h5py
import numpy as np


def summary(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


def history(d):
    with h5py.File(os.path.join(d, "run.h5"), "r") as h5:
        return {k: h5["history"][k][:] for k in h5["history"].keys()}


def tangent_in(h, stress_key, lo, hi):
    """Slopes of stress and lateral gauge strain against axial gauge strain over the
    pre-peak samples with stress in [lo, hi]."""
    s = h[stress_key]
    peak = int(np.argmax(s))
    k = np.arange(len(s)) <= peak
    m = k & (s >= lo) & (s <= hi)
    if m.sum() < 3:
        return None, None
    a, l = h["gauge_axial_strain"][m], h["gauge_lateral_strain"][m]
    return float(np.polyfit(a, s[m], 1)[0]), float(np.polyfit(a, l, 1)[0])


def ms(v):
    v = [x for x in v if x is not None]
    if not v:
        return None, None
    return float(np.mean(v)), float(np.std(v, ddof=1)) if len(v) > 1 else 0.0


def std_interval(sd, n):
    """The 90% confidence interval of a standard deviation from n normal samples (chi-square)."""
    if sd is None or n < 3:
        return ""
    try:
        from scipy.stats import chi2
    except ImportError:
        return ""
    lo = sd * np.sqrt((n - 1) / chi2.ppf(0.95, n - 1))
    hi = sd * np.sqrt((n - 1) / chi2.ppf(0.05, n - 1))
    return "; 90%% interval %.4f-%.4f" % (lo, hi)


def pm(m, s, scale=1.0, d=3):
    return "-" if m is None else "%.*f +- %.*f" % (d, m / scale, d, s / scale)


def main():
    out = sys.argv[1]
    runs = {}
    for d in sorted(glob.glob(os.path.join(out, "*_s[0-9]*"))):
        kind, rest = os.path.basename(d).split("_", 1)
        mat, size_seed = rest.rsplit("_", 2)[0], rest.rsplit("_", 2)[1:]
        size, seed = size_seed[0], int(size_seed[1][1:])
        try:
            s = summary(d)
        except (OSError, json.JSONDecodeError):
            continue
        runs.setdefault((kind, mat, size), []).append((seed, d, s))
    rows, checks, result = [], [], {}
    for mat in ("table1_concrete", "table2_calibrated"):
        per = runs.get(("periodic", mat, "25x50"), [])
        per_h = {seed: history(d) for seed, d, s in per if s.get("status") == "completed"}
        per_e, per_nu = ms([s.get("youngs_modulus_pa") for _, _, s in per]), ms([s.get("poisson_ratio") for _, _, s in per])
        for size in ("12x24", "25x50", "54x108"):
            w = runs.get(("walled", mat, size), [])
            if not w:
                continue
            done = [(seed, d, s) for seed, d, s in w if s.get("status") == "completed"]
            g = lambda k: [s.get(k) for _, _, s in done]
            e, nu = ms(g("youngs_modulus_pa")), ms(g("poisson_ratio"))
            es, nus = ms(g("youngs_modulus_secant_pa")), ms(g("poisson_ratio_secant"))
            eb, nub = ms(g("youngs_modulus_boundary_secant_pa")), ms(g("poisson_ratio_boundary_secant"))
            # The periodic cell over each walled case's own window, paired by seed.
            same_e, same_nu = [], []
            for seed, d, s in done:
                if seed in per_h and s.get("modulus_stress_from_pa") is not None:
                    pe, pn = tangent_in(per_h[seed], "deviatoric_stress", s["modulus_stress_from_pa"],
                                        s["modulus_stress_to_pa"])
                    same_e.append(pe)
                    same_nu.append(pn)
            pse, psn = ms(same_e), ms(same_nu)
            window = ms(g("modulus_stress_from_pa")), ms(g("modulus_stress_to_pa"))
            warned = sum(1 for _, _, s in done if s.get("warnings"))
            rows.append("| %s | %s | %d/%d | %s | %s | %s | %s | %s | %s | %s | %s | %s-%s | %d |" % (
                mat, size, len(done), len(w), pm(*e, 1e9, 2), pm(*nu, 1, 3), pm(*es, 1e9, 2), pm(*nus, 1, 3),
                pm(*eb, 1e9, 2), pm(*nub, 1, 3), pm(*pse, 1e9, 2), pm(*psn, 1, 3),
                "-" if window[0][0] is None else "%.1f" % (window[0][0] / 1e6),
                "-" if window[1][0] is None else "%.1f" % (window[1][0] / 1e6), warned))
            nus_all = [x for x in g("poisson_ratio") if x is not None]
            inside = all(0 < x < 1 for x in nus_all) and len(nus_all) == len(w)
            checks.append(("%s %s: nu inside (0, 1) in every case" % (mat, size), inside,
                           "nu %s" % ", ".join("%.3f" % x for x in nus_all)))
            if size != "12x24":
                checks.append(("%s %s: nu seed std <= 0.03" % (mat, size), nu[1] is not None and nu[1] <= 0.03,
                               "std %.4f over %d seeds%s" % (nu[1] if nu[1] is not None else float("nan"),
                                                             len(nus_all), std_interval(nu[1], len(nus_all)))))
                if psn[0] is not None:
                    checks.append(("%s %s: walled gauge nu within 0.03 of the periodic cell's (same window)" % (mat, size),
                                   abs(nu[0] - psn[0]) <= 0.03, "%.3f against %.3f" % (nu[0], psn[0])))
                    checks.append(("%s %s: walled gauge E within 3%% of the periodic cell's (same window)" % (mat, size),
                                   abs(e[0] / pse[0] - 1) <= 0.03, "%.2f against %.2f GPa" % (e[0] / 1e9, pse[0] / 1e9)))
            result["%s_%s" % (mat, size)] = {"E": e, "nu": nu, "E_secant": es, "nu_secant": nus, "E_boundary": eb,
                                             "nu_boundary": nub, "E_periodic_same_window": pse,
                                             "nu_periodic_same_window": psn}
        result["%s_periodic_own" % mat] = {"E": per_e, "nu": per_nu}
        per_nus = [s.get("poisson_ratio") for _, _, s in per if s.get("poisson_ratio") is not None]
        if per_nu[1] is not None:
            checks.append(("%s periodic cell 25x50 (its gauge on the middle half): its own nu seed std, for scale" % mat,
                           per_nu[1] <= 0.03, "std %.4f over %d seeds%s" % (per_nu[1], len(per_nus),
                                                                          std_interval(per_nu[1], len(per_nus)))))
        rows.append("| %s | periodic 25x50, its own window | %d | %s | %s | | | | | | | | |" % (
            mat, len(per), pm(*per_e, 1e9, 2), pm(*per_nu, 1, 3)))
    md = ["# Strain gauges: walled UCS against the periodic cell (issue #34)", "",
          "`bash bench/gauge/run_gauge_validation.sh build/bin/bpm2d OUT` then `/usr/bin/python3 "
          "bench/gauge/gauge_report.py OUT`. Seed mean +- standard deviation over the seeds run (5 unless the "
          "completed column says more). E in GPa.", "",
          "- *gauge*: tangents at 50% of the peak (40-60%) of the interior's affine fit (the new "
          "`youngs_modulus_pa`, `poisson_ratio`); *gauge secant*: 25-50% of the peak; *boundary secant*: "
          "platen strain and side bands, the figures reported before 0.3.",
          "- *periodic, same window*: the periodic cell's gauge tangents over each walled case's own stress "
          "window (paired by seed; a nu is only comparable at a stated stress range).", "",
          "| material | size | completed | gauge E | gauge nu | gauge secant E | gauge secant nu | boundary secant E | "
          "boundary secant nu | periodic E, same window | periodic nu, same window | window MPa | warned |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"] + rows + ["", "## Checks", ""]
    md += ["- %s: **%s** (%s)" % (c, "met" if ok else "MISSED", t) for c, ok, t in checks]
    with open(os.path.join(out, "gauge_validation.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, "gauge_validation.json"), "w") as f:
        json.dump({"table": result, "checks": [{"check": c, "met": ok, "measured": t} for c, ok, t in checks]}, f,
                  indent=1)
    print("\n".join(md))


if __name__ == "__main__":
    main()
