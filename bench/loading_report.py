#!/usr/bin/env python3
"""Is quasi-static loading a legitimate default? The verdict from accuracy rows.

    /usr/bin/python3 bench/loading_report.py [folder ...]
    /usr/bin/python3 bench/loading_report.py --test shear [folder ...]

Reads accuracy.jsonl in each folder (default bench/results/accuracy_loading and
bench/results/ucs_54x108), groups the rows by specimen (width x height, seed), takes each
group's "reference" (time-step factor 0.2, 0.004 m/s, constant rate) as converged, and
writes accuracy_loading.md into the first folder: the UCS and E error and the step count
of every loading case of every specimen, and whether each case stays within 1% of the
reference on every specimen (the rule for making it the default, issue #12).

With --test shear (or brazilian) it reads the direct-shear rows (default folder
bench/results/accuracy_shear, bench/run_shear_accuracy.sh; Brazilian:
bench/results/accuracy_brazilian), groups them by Rmin (diameter) and seed, and writes
accuracy_shear.md (accuracy_brazilian.md): the strength error and a second figure at the peak.
"""
import json
import os
import sys

LIMIT = 0.01
AUTO_MIN_DISCS = 3000  # LoadingSpec::auto_min_discs
# Where auto runs quasi-static: ShearTestSpec's auto_min_discs (specimens/lab_tests.hpp);
# the Brazilian test's auto is constant (the UCS's threshold shown for comparison).
AUTO_MIN_DISCS_OF = {"shear": 1800, "brazilian": 3000}
CASES = ["factor_0.8", "quasi_static", "quasi_static_first_crack", "quasi_static_x16"]
LABEL = {
    "factor_0.8": "constant 0.016 m/s (the paper's protocol)",
    "quasi_static": "quasi-static, defaults (x8, onset 0.1% broken)",
    "quasi_static_first_crack": "quasi-static, back at the first broken bond",
    "quasi_static_x16": "quasi-static, x16",
}


def case_errors(groups, case, keep, measures):
    """One loading case over the kept specimens: each specimen's |relative error| against
    its reference for every key in `measures` (inf for a case that stopped), its steps
    against the constant rate's, and |measures[0]| against the constant rate."""
    errs, ratios, vs = [], [], []
    for key, g in groups.items():
        ref, r, base = g.get("reference"), g.get(case), g.get("factor_0.8")
        if not (ref and r and ref.get("completed") and keep(key, ref)):
            continue
        if not r.get("completed"):
            errs.append(tuple(float("inf") for _ in measures))
            continue
        errs.append(tuple(abs(r[m] / ref[m] - 1) for m in measures))
        if base:
            ratios.append(r["steps"] / base["steps"])
            vs.append(abs(r[measures[0]] / base[measures[0]] - 1))
    return errs, ratios, vs


def read_groups(folders, key_of):
    """The rows of accuracy.jsonl in each folder, grouped by specimen: key_of(row) gives
    the row's specimen key, or None for a row of another test; the newest row of each case."""
    groups = {}
    for folder in folders:
        path = os.path.join(folder, "accuracy.jsonl")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            for line in f:
                r = json.loads(line)
                key = key_of(r)
                if key is not None:
                    groups.setdefault(key, {})[r["case"]] = r
    return groups


def table_rows(groups, cases):
    """(key, case, row, reference, constant-rate row) for every case of every specimen
    whose reference completed, in specimen order."""
    for key in sorted(groups):
        g = groups[key]
        ref = g.get("reference")
        if not ref or not ref.get("completed"):
            continue
        for case in cases:
            r = g.get(case)
            if r:
                yield key, case, r, ref, g.get("factor_0.8")


def load(folders):
    return read_groups(folders, lambda r: (r["width_mm"], r["height_mm"], r["seed"])
                       if "width_mm" in r and r.get("real") == "double" and r.get("test", "ucs") == "ucs" else None)


def main():
    folders = sys.argv[1:] or ["bench/results/accuracy_loading", "bench/results/ucs_54x108"]
    groups = load(folders)
    md = ["# Quasi-static loading against the slow reference, over sizes and seeds", "",
          "`bash bench/run_loading_accuracy.sh` (one thread per run), then "
          "`/usr/bin/python3 bench/loading_report.py`. Each specimen (Table-1 concrete, Rmin 0.27 mm, "
          "one genesis per seed, saved and reloaded for every case) is tested with the slow reference "
          "(factor 0.2, 0.004 m/s, constant rate) and with each loading case at the default "
          "factor 0.8 and 0.016 m/s. Errors are against that specimen's own reference.", "",
          "The last column isolates the controller: the UCS of each case against the same specimen "
          "loaded at the constant 0.016 m/s (the paper's protocol, the user's rate) rather than against "
          "the slow reference.", "",
          "| specimen (mm) | seed | discs | case | steps | steps vs constant | UCS (MPa) | UCS error | E error | UCS vs constant |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for key, case, r, ref, base in table_rows(groups, CASES):
        if not r.get("completed"):
            md.append("| %gx%g | %d | %d | %s | %d | | stopped: %s | | | |" % (
                key[0], key[1], key[2], r["n"], case, r["steps"], r.get("failure", "")[:80]))
            continue
        eu = (r["ucs_pa"] - ref["ucs_pa"]) / ref["ucs_pa"]
        ee = (r["youngs_modulus_pa"] - ref["youngs_modulus_pa"]) / ref["youngs_modulus_pa"]
        ratio = r["steps"] / base["steps"] if base else float("nan")
        vs = 100 * (r["ucs_pa"] / base["ucs_pa"] - 1) if base and base.get("completed") else float("nan")
        md.append("| %gx%g | %d | %d | %s | %d | %.2f | %.2f | %+.2f%% | %+.2f%% | %+.2f%% |" % (
            key[0], key[1], key[2], r["n"], case, r["steps"], ratio, r["ucs_pa"] / 1e6, 100 * eu, 100 * ee, vs))
    sizes = sorted({(k[0], k[1]) for k in groups if "reference" in groups[k]})
    seeds = sorted({k[2] for k in groups if "reference" in groups[k]})
    md += ["", "Specimens: %s mm; seeds %s." % (", ".join("%gx%g" % s for s in sizes), ", ".join(map(str, seeds)))]

    def verdict(title, keep):
        md.extend(["", title, "",
                   "| case | specimens | worst UCS error | worst E error | steps vs constant (mean) | within 1% everywhere | worst UCS vs constant |",
                   "|---|---|---|---|---|---|---|"])
        for case in CASES:
            errs, ratios, vs = case_errors(groups, case, keep, ("ucs_pa", "youngs_modulus_pa"))
            if not errs:
                continue
            wu, we = max(e[0] for e in errs), max(e[1] for e in errs)
            mean = sum(ratios) / len(ratios) if ratios else float("nan")
            md.append("| %s | %d | %.2f%% | %.2f%% | %.2f | %s | %.2f%% |" % (
                LABEL[case], len(errs), 100 * wu, 100 * we, mean, "yes" if wu <= LIMIT and we <= LIMIT else "no",
                100 * max(vs) if vs else float("nan")))

    verdict("All specimens:", lambda key, ref: True)
    verdict("Specimens of at least %d discs (where `loading = \"auto\"` runs quasi-static):" % AUTO_MIN_DISCS,
            lambda key, ref: ref["n"] >= AUTO_MIN_DISCS)
    verdict("Specimens under %d discs (where `auto` keeps the constant rate):" % AUTO_MIN_DISCS,
            lambda key, ref: ref["n"] < AUTO_MIN_DISCS)
    md.append("")
    with open(os.path.join(folders[0], "accuracy_loading.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


TESTS = {
    # test: default folder, strength, second figure (label), specimen key and its label, title, how made
    "shear": ("bench/results/accuracy_shear", "shear_strength_pa", ("displacement_at_peak_m", "displacement at peak"),
              "rmin_mm", "Rmin (mm)", "the direct shear test",
              "`bash bench/run_shear_accuracy.sh` (one thread per run), then "
              "`/usr/bin/python3 bench/loading_report.py --test shear`. Each specimen is the study's notched "
              "75 x 100 mm box (Table-1 concrete, 8 MPa normal stress held by the servo wall; one genesis per "
              "Rmin and seed, saved and reloaded for every case)"),
    "brazilian": ("bench/results/accuracy_brazilian", "tensile_strength_pa", ("strain_at_peak", "closure / D at peak"),
                  "width_mm", "D (mm)", "the Brazilian test",
                  "`bash bench/run_brazilian_accuracy.sh` (one thread per run), then "
                  "`/usr/bin/python3 bench/loading_report.py --test brazilian`. Each specimen is a disc of "
                  "Table-1 concrete at Rmin 0.27 mm (one genesis per diameter and seed, saved and reloaded for "
                  "every case)"),
}


def strength_main(folders, test):
    """Shear or Brazilian rows: the strength against each specimen's own slow reference."""
    default, key_strength, (key_second, label_second), key_size, label_size, title, made = TESTS[test]
    folders = folders or [default]
    groups = read_groups(folders, lambda r: (r[key_size], r["seed"])
                         if r.get("test") == test and r.get("real") == "double" else None)
    md = ["# Quasi-static loading of %s against the slow reference" % title, "",
          made + ", tested with the slow reference (factor 0.2, "
          "0.004 m/s, constant rate) and with each loading case at the default factor 0.8 and 0.016 m/s. "
          "Errors are against that specimen's own reference; the last column is the strength "
          "against the same specimen at the constant 0.016 m/s (the paper's protocol).", "",
          "| %s | seed | discs | case | steps | steps vs constant | strength (MPa) | strength error | "
          "%s error | strength vs constant |" % (label_size, label_second),
          "|---|---|---|---|---|---|---|---|---|---|"]
    cases = [c for c in CASES if c != "quasi_static_x16"]

    def err(r, ref, key):
        return r[key] / ref[key] - 1

    for key, case, r, ref, base in table_rows(groups, cases):
        if not r.get("completed"):
            md.append("| %g | %d | %d | %s | %d | | stopped: %s | | | |" % (
                key[0], key[1], r["n"], case, r["steps"], r.get("failure", "")[:80]))
            continue
        ratio = r["steps"] / base["steps"] if base else float("nan")
        vs = 100 * err(r, base, key_strength) if base else float("nan")
        md.append("| %g | %d | %d | %s | %d | %.2f | %.2f | %+.2f%% | %+.2f%% | %+.2f%% |" % (
            key[0], key[1], r["n"], case, r["steps"], ratio, r[key_strength] / 1e6,
            100 * err(r, ref, key_strength), 100 * err(r, ref, key_second), vs))

    def verdict(title, keep):
        md.extend(["", title, "",
                   "| case | specimens | worst strength error | steps vs constant (mean) | within 1% everywhere | "
                   "worst strength vs constant |", "|---|---|---|---|---|---|"])
        for case in cases:
            errs, ratios, vs = case_errors(groups, case, keep, (key_strength,))
            errs = [e[0] for e in errs]
            if errs:
                md.append("| %s | %d | %.2f%% | %.2f | %s | %.2f%% |" % (
                    LABEL[case], len(errs), 100 * max(errs), sum(ratios) / max(len(ratios), 1),
                    "yes" if max(errs) <= LIMIT else "no", 100 * max(vs) if vs else float("nan")))

    verdict("All specimens:", lambda key, ref: True)
    least = AUTO_MIN_DISCS_OF[test]
    verdict("Specimens of at least %d discs%s:" % (
        least, " (where `loading = \"auto\"` runs quasi-static)" if test == "shear" else ""),
        lambda key, ref: ref["n"] >= least)
    verdict("Specimens under %d discs:" % least, lambda key, ref: ref["n"] < least)
    md.append("")
    with open(os.path.join(folders[0], "accuracy_%s.md" % test), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    if sys.argv[1:2] == ["--test"]:
        if len(sys.argv) < 3 or sys.argv[2] not in TESTS:
            sys.exit("loading_report.py: --test takes shear or brazilian (the UCS is the default)")
        strength_main(sys.argv[3:], sys.argv[2])
    else:
        main()
