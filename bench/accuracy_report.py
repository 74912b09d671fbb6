#!/usr/bin/env python3
"""Table, Pareto plot and recommendation from `bpm2d-bench --accuracy` runs.

    /usr/bin/python3 bench/accuracy_report.py [bench/results]

Reads accuracy.jsonl (the newest row of each case and real type), takes the case
"reference" (smallest step, slowest loading) as converged, and writes accuracy.md and
accuracy_pareto.png: wall time against the UCS error of every case, the Pareto front
marked, and the fastest setting that keeps UCS within 1% of the reference.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "bench/results"
    rows = {}
    with open(os.path.join(folder, "accuracy.jsonl")) as f:
        for line in f:
            r = json.loads(line)
            rows[(r["case"], r["real"])] = r  # the newest of each
    ref = rows.get(("reference", "double"))
    if ref is None:
        sys.exit("accuracy.jsonl has no double-precision reference case")
    failed = [r for r in rows.values() if not r.get("completed", True) or "failure" in r]
    out = []
    for (case, real), r in sorted(rows.items(), key=lambda kv: kv[1]["wall_s"]):
        if r in failed:
            continue
        err_ucs = (r["ucs_pa"] - ref["ucs_pa"]) / ref["ucs_pa"]
        err_e = (r["youngs_modulus_pa"] - ref["youngs_modulus_pa"]) / ref["youngs_modulus_pa"]
        err_c = (r["cracks"] - ref["cracks"]) / ref["cracks"]
        out.append(dict(r, err_ucs=err_ucs, err_e=err_e, err_cracks=err_c))
    # Pareto front: no other case both faster and closer in UCS.
    for r in out:
        r["pareto"] = not any(o["wall_s"] < r["wall_s"] and abs(o["err_ucs"]) <= abs(r["err_ucs"]) and o is not r
                              for o in out)
    # Recommend by step count (the same specimen, so cost is proportional to steps; wall
    # times here carry the noise of two runs sharing the machine); between settings
    # within 2% of the fewest steps, prefer physical inertia (no density scaling).
    within = [r for r in out if abs(r["err_ucs"]) <= 0.01 and r["case"] != "reference" and r["real"] == "double"]
    best = None
    if within:
        fewest = min(r["steps"] for r in within)
        near = [r for r in within if r["steps"] <= 1.02 * fewest]
        best = min(near, key=lambda r: (r["density_scaling"], r["steps"]))
    md = ["# Run time against error: UCS of the %d-disc 25 x 50 mm Table-1 specimen" % ref["n"], "",
          "`./build/bin/bpm2d-bench --accuracy --threads 1` then `/usr/bin/python3 bench/accuracy_report.py` "
          "(one thread per run; two runs at a time on this 2-core machine, so wall times carry about +-15%).",
          "Every case loads the same specimen (one genesis, saved as a checkpoint) and changes one setting from "
          "the default (time-step factor 0.8, platens at 0.016 m/s each, skin 0.2 Rmin, no density scaling). "
          "Errors are against the reference: factor %.2g at %.3g m/s." % (ref["factor"], ref["velocity"]), "",
          "| case | real | factor | v (m/s) | skin (Rmin) | density scaling | wall s | steps | UCS (MPa) | "
          "UCS error | E error | crack-count error | energy closure | Pareto |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in out:
        md.append("| %s | %s | %.2g | %.3g | %.2g | %s | %.1f | %d | %.2f | %+.2f%% | %+.2f%% | %+.1f%% | %.1e | %s |" % (
            r["case"], r["real"], r["factor"], r["velocity"], r["skin_rmin"], "on" if r["density_scaling"] else "off",
            r["wall_s"], r["steps"], r["ucs_pa"] / 1e6, 100 * r["err_ucs"], 100 * r["err_e"], 100 * r["err_cracks"],
            r["energy_closure_max"], "yes" if r["pareto"] else ""))
    for r in failed:
        md.append("| %s | %s | %.2g | %.3g | %.2g | %s | %.1f | %d | stopped: %s | | | | | |" % (
            r["case"], r["real"], r["factor"], r["velocity"], r["skin_rmin"], "on" if r["density_scaling"] else "off",
            r["wall_s"], r["steps"], r["failure"].replace("|", "/")))
    md.append("")
    if best:
        default = rows.get(("factor_0.8", "double"), best)
        md.append("**Recommendation**: `%s` (factor %.2g, %.3g m/s, skin %.2g Rmin, density scaling %s, %s) is the "
                  "cheapest setting within 1%% of the reference UCS: %d steps (%.1f s), UCS error %+.2f%%, E error "
                  "%+.2f%%, crack-count error %+.1f%%; the default case takes %d steps (%.1f s), %.1fx more." % (
                      best["case"], best["factor"], best["velocity"], best["skin_rmin"],
                      "on" if best["density_scaling"] else "off", best["real"], best["steps"], best["wall_s"],
                      100 * best["err_ucs"], 100 * best["err_e"], 100 * best["err_cracks"], default["steps"],
                      default["wall_s"], default["steps"] / best["steps"]))
    skins = [abs(r["err_ucs"]) for r in out if r["case"].startswith("skin_") and r["real"] == "double"]
    sweep = [r for r in out if r["real"] == "double" and r["case"].startswith(("factor_", "velocity_"))]
    sweep_ucs = [abs(r["err_ucs"]) for r in sweep] or [0]
    sweep_e = [abs(r["err_e"]) for r in sweep] or [0]
    sweep_c = [abs(r["err_cracks"]) for r in sweep] or [0]
    if skins:
        md.append("")
        md.append("**Noise floor**: the neighbour skin changes no force, only when the contact lists are rebuilt "
                  "(and so the summation order after reordering), yet it moves the UCS by up to %.2f%%: a bonded "
                  "specimen near its peak is chaotic, so differences below that are not resolved by one seed. "
                  "Over the time-step factors and loading velocities swept, the UCS moves by at most %.2f%%, Young's "
                  "modulus by at most %.2f%% and the crack count by up to %.0f%%." % (100 * max(skins), 100 * max(sweep_ucs), 100 * max(sweep_e), 100 * max(sweep_c)))
    floats = [r for r in rows.values() if r["real"] == "float"]
    if floats:
        parts = []
        for r in floats:
            if "failure" in r:
                parts.append("at %.3g m/s it was stopped at step %d (%s)" % (
                    r["velocity"], r["steps"], r["failure"].split(";")[0].split(": ", 1)[-1]))
            else:
                parts.append("at %.3g m/s it ran with energy closure %.2g and a UCS %+.1f%% off" % (
                    r["velocity"], r["energy_closure_max"], 100 * (r["ucs_pa"] - ref["ucs_pa"]) / ref["ucs_pa"]))
        md.append("")
        md.append("**Float against double**: " + "; ".join(parts) + ". In float, positions near 0.025 m are "
                  "resolved to about 2e-9 m, coarser than one step's platen travel (1e-9 m at 0.016 m/s), so the "
                  "integration injects energy: float needs positions relative to a local origin (or double "
                  "positions and float elsewhere) before it is usable for lab tests at this scale.")
    md.append("")
    md.append("![Pareto plot](accuracy_pareto.png)")
    with open(os.path.join(folder, "accuracy.md"), "w") as f:
        f.write("\n".join(md) + "\n")

    fig, ax = plt.subplots(figsize=(6, 4.2))
    for r in out:
        err = max(abs(r["err_ucs"]), 1e-5)
        ax.plot(r["wall_s"], 100 * err, "o", color="tab:red" if r["pareto"] else "tab:blue", ms=5)
        ax.annotate(r["case"] + ("" if r["real"] == "double" else " (float)"), (r["wall_s"], 100 * err),
                    fontsize=6, xytext=(3, 2), textcoords="offset points")
    front = sorted([r for r in out if r["pareto"]], key=lambda r: r["wall_s"])
    ax.plot([r["wall_s"] for r in front], [100 * max(abs(r["err_ucs"]), 1e-5) for r in front], "-",
            color="tab:red", lw=0.8, label="Pareto front")
    ax.axhline(1.0, color="grey", ls="--", lw=0.8, label="1% of the reference UCS")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the UCS test (s, one thread)")
    ax.set_ylabel("|UCS error| against the reference (%)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "accuracy_pareto.png"), dpi=100)
    print("\n".join(md))


if __name__ == "__main__":
    main()
