#!/usr/bin/env python3
"""Tabulates bench/pair_ab.sh: per case, each side's median rate, the median (range) of the
per-round after/before ratios, and the update + gather cost a disc-step (ns).

    python3 bench/pair_report.py OUTDIR
Standard library only.
"""
import glob
import json
import statistics
import sys


def rows_of(out, side):
    rows = []
    for path in sorted(glob.glob(f"{out}/{side}_*/results.jsonl")):
        rnd = path.split(f"{side}_")[-1].split("/")[0]
        for line in open(path):
            if line.strip():
                r = json.loads(line)
                r["round"] = rnd
                rows.append(r)
    return rows


def main():
    out = sys.argv[1]
    before, after = rows_of(out, "before"), rows_of(out, "after")
    print("| case | rounds | before M/s | after M/s | after / before (median, range) | update + gather ns a disc-step |")
    print("|---|---|---|---|---|---|")
    for case in sorted({r["case"] for r in before}):
        b = [r for r in before if r["case"] == case]
        ratios, ub, ua, rb, ra = [], [], [], [], []
        for x in b:
            y = [r for r in after if r["case"] == case and r["round"] == x["round"]]
            if not y:
                continue
            y = y[0]
            ratios.append(y["particle_steps_per_s"] / x["particle_steps_per_s"])
            rb.append(x["particle_steps_per_s"] / 1e6)
            ra.append(y["particle_steps_per_s"] / 1e6)
            ub.append(x["share_integrate"] / x["particle_steps_per_s"] * 1e9)
            ua.append(y["share_integrate"] / y["particle_steps_per_s"] * 1e9)
        if ratios:
            print(f"| {case} | {len(ratios)} | {statistics.median(rb):.2f} | {statistics.median(ra):.2f} | "
                  f"{statistics.median(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f}) | "
                  f"{statistics.median(ub):.1f} -> {statistics.median(ua):.1f} |")


if __name__ == "__main__":
    main()
