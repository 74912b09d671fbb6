#!/usr/bin/env python3
"""Loading protocols as ensembles: a protocol's bias told from the chaos of a peak.

    /usr/bin/python3 bench/loading_ensemble.py ENSEMBLE_DIR [ROWS_DIR]

Reads every accuracy.jsonl under ENSEMBLE_DIR (bench/run_loading_ensemble.sh) and, for a
specimen whose ensemble has no reference member, the "reference" row of ROWS_DIR/<material>/
accuracy.jsonl (bench/run_loading_accuracy_weak.sh): the same run (a constant-rate path
did not change since), whose E was read from the platens' stress (marked *). A case "<protocol>_p<k>" is the protocol with its
platen speed moved by k parts in 1e9; the unperturbed case is member 0. Per specimen and
protocol it writes the mean and the seed-free scatter (standard deviation over members)
of the UCS and of E, and the protocol's bias against the reference ensemble with its
standard error, into ENSEMBLE_DIR/loading_ensemble.md.
"""
import glob
import json
import math
import os
import re
import sys

PROTOCOLS = [("reference", "slow reference (f 0.2, 0.004 m/s, constant)"),
             ("factor_0.8", "constant 0.016 m/s"),
             ("quasi_static", "quasi-static, ramps (default)"),
             ("quasi_static_steps", "quasi-static, steps (before)")]


def read_rows(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def stats(values):
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else float("nan")
    return n, mean, sd


def main():
    ens = sys.argv[1]
    rows_dir = sys.argv[2] if len(sys.argv) > 2 else None
    rows = []
    for path in sorted(glob.glob(os.path.join(ens, "**", "accuracy.jsonl"), recursive=True)):
        rows += read_rows(path)
    materials = sorted({r["material"] for r in rows})
    have_ref = {(r["material"], r["width_mm"], r["height_mm"], r["seed"]) for r in rows if r["case"] == "reference"}
    if rows_dir:
        for mat in materials:
            path = os.path.join(rows_dir, mat, "accuracy.jsonl")
            if os.path.exists(path):
                for r in read_rows(path):
                    if r["case"] == "reference" and (mat, r["width_mm"], r["height_mm"], r["seed"]) not in have_ref:
                        r["platen_e"] = True
                        rows.append(r)
    groups = {}
    for r in rows:
        if not r.get("completed"):
            continue
        m = re.fullmatch(r"(.*?)(?:_p(\d+))?", r["case"])
        key = (r["material"], "%gx%g" % (r["width_mm"], r["height_mm"]), r["seed"])
        groups.setdefault(key, {}).setdefault(m.group(1), []).append(r)
    out = ["# Loading protocols as ensembles (issue #34 item 5)", "",
           "`bash bench/run_loading_ensemble.sh BIN_DIR OUT 2`, then `/usr/bin/python3 bench/loading_ensemble.py OUT "
           "bench/results/accuracy_loading_weak`. Each member is one run of the protocol with its platen speed moved "
           "by k parts in 1e9 (member 0: unmoved): physically the same test, but the last bits of the path differ, and "
           "a specimen's peak amplifies them into a scatter of a few percent. The bias of a protocol is its ensemble "
           "mean against the reference ensemble's, +- the standard error of that difference; E and the UCS in GPa "
           "and MPa, mean +- standard deviation over the members. E is the gauge's (its band's stress against its "
           "strain); *: a reference run before E was read so, its E from the platens' stress (at a constant rate "
           "the two differ by 0.1-0.3%). The last column: E from the platens' stress against the reference's.", ""]
    out += ["| material | specimen | seed | protocol | members | UCS | E | UCS bias | E bias | nu | E of the platens' "
            "stress, bias | UCS against the constant rate | steps (mean) |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    summary = {}
    for key in sorted(groups):
        g = groups[key]
        ref = g.get("reference")
        if not ref:
            continue
        _, ru, rsu = stats([r["ucs_pa"] / 1e6 for r in ref])
        _, re_, rse = stats([r["youngs_modulus_pa"] / 1e9 for r in ref])
        nr = len(ref)
        for name, label in PROTOCOLS:
            members = g.get(name)
            if not members:
                continue
            n, u, su = stats([r["ucs_pa"] / 1e6 for r in members])
            _, e, se = stats([r["youngs_modulus_pa"] / 1e9 for r in members])
            steps = sum(r["steps"] for r in members) / n
            nus = [r["poisson_ratio"] for r in members if "poisson_ratio" in r]
            nu_text = "%.3f%s" % (sum(nus) / len(nus), " +- %.3f" % stats(nus)[2] if len(nus) > 1 else "") if nus else "-"
            pe = [r.get("youngs_modulus_platen_stress_pa", r["youngs_modulus_pa"] if r.get("platen_e") else None)
                  for r in members]
            ref_pe = [r.get("youngs_modulus_platen_stress_pa", r["youngs_modulus_pa"] if r.get("platen_e") else None)
                      for r in ref]
            pe, ref_pe = [x for x in pe if x], [x for x in ref_pe if x]
            pe_text = "-"
            if pe and ref_pe:
                pe_text = "%.4f (%+.2f%%)" % (sum(pe) / len(pe) / 1e9, 100 * (sum(pe) / len(pe) / (sum(ref_pe) / len(ref_pe)) - 1))

            def bias(mean, sd, rmean, rsd):
                # Standard error of the difference of two means; a one-member side adds
                # the other side's scatter as its own (one draw of the same spread).
                spread = [x for x in (sd, rsd) if not math.isnan(x)]
                s = max(spread) if spread else float("nan")
                a = (sd if not math.isnan(sd) else s) ** 2 / n
                b = (rsd if not math.isnan(rsd) else s) ** 2 / nr
                return 100 * (mean / rmean - 1), 100 * math.sqrt(a + b) / rmean

            ub, ube = bias(u, su, ru, rsu)
            eb, ebe = bias(e, se, re_, rse)
            sd_text = lambda x: "" if math.isnan(x) else " +- %.3f" % x
            star = "*" if any(r.get("platen_e") for r in members) else ""
            # The control's own effect: against the constant rate's ensemble on the same specimen.
            vs_constant = ""
            base = g.get("factor_0.8")
            if base and name not in ("reference", "factor_0.8"):
                nb, bu, bsu = stats([r["ucs_pa"] / 1e6 for r in base])
                spread = [x for x in (su, bsu) if not math.isnan(x)]
                sp = max(spread) if spread else float("nan")
                se_ = math.sqrt((su if not math.isnan(su) else sp) ** 2 / n + (bsu if not math.isnan(bsu) else sp) ** 2 / nb)
                vs_constant = "%+.2f%% +- %.2f" % (100 * (u / bu - 1), 100 * se_ / bu)
                summary.setdefault((key[0], name + "|vs"), []).append((100 * (u / bu - 1), 100 * se_ / bu, 0, 0, key))
            row = "| %s | %s | %d | %s | %d | %.3f%s | %.4f%s%s | %s | %s | %s | %s | %s | %.0f |" % (
                key[0], key[1], key[2], label, n, u, sd_text(su), e, sd_text(se), star,
                "" if name == "reference" else "%+.2f%% +- %.2f" % (ub, ube),
                "" if name == "reference" else "%+.2f%% +- %.2f" % (eb, ebe), nu_text, pe_text, vs_constant, steps)
            out.append(row)
            if name != "reference":
                summary.setdefault((key[0], name), []).append((ub, ube, eb, ebe, key))
    out += ["", "Worst bias per material and protocol (its standard error beside it):", "",
            "| material | protocol | specimens | worst UCS bias | worst E bias |", "|---|---|---|---|---|"]
    for (mat, name), items in sorted(summary.items()):
        if name.endswith("|vs"):
            continue
        wu = max(items, key=lambda t: abs(t[0]))
        we = max(items, key=lambda t: abs(t[2]))
        out.append("| %s | %s | %d | %+.2f%% +- %.2f (%s) | %+.2f%% +- %.2f (%s) |" % (
            mat, dict(PROTOCOLS)[name], len(items), wu[0], wu[1], "%s s%d" % wu[4][1:], we[2], we[3],
            "%s s%d" % we[4][1:]))
    out += ["", "The control's own effect on the UCS (its ensemble against the constant rate's, same specimen):", "",
            "| material | protocol | specimens | worst UCS against the constant rate |", "|---|---|---|---|"]
    for (mat, name), items in sorted(summary.items()):
        if not name.endswith("|vs"):
            continue
        w = max(items, key=lambda t: abs(t[0]))
        out.append("| %s | %s | %d | %+.2f%% +- %.2f (%s) |" % (mat, dict(PROTOCOLS)[name[:-3]], len(items), w[0], w[1],
                                                          "%s s%d" % w[4][1:]))
    text = "\n".join(out) + "\n"
    with open(os.path.join(ens, "loading_ensemble.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
