#!/usr/bin/env python3
"""Crack thresholds of the walled Table-1 25x50 mm UCS runs of the gauge validation
(issue #34 "Tests it must pass": sigma_ci < sigma_cd < peak in every seed, each method's
value reported).

    /usr/bin/python3 bench/gauge/threshold_table.py OUT [material] [size]

OUT is the folder of bench/gauge/run_gauge_validation.sh; prints a markdown table.
"""
import json
import os
import sys

out = sys.argv[1]
mat = sys.argv[2] if len(sys.argv) > 2 else "table1_concrete"
size = sys.argv[3] if len(sys.argv) > 3 else "25x50"


def mpa(d, key):
    v = d.get(key)
    return None if v is None else v / 1e6


def cell(v):
    return "-" if v is None else "%.1f" % v


print("| seed | sigma_ci, crack count | sigma_ci, lateral gauge | sigma_cd, gauge | sigma_cd, whole specimen "
      "| peak | cracks at peak | sigma_ci (count) < sigma_cd (specimen) < peak |")
print("|---|---|---|---|---|---|---|---|")
met = 0
seeds = 0
for seed in range(1, 100):
    path = os.path.join(out, "walled_%s_%s_s%d" % (mat, size, seed), "summary.json")
    if not os.path.exists(path):
        break
    d = json.load(open(path))
    ci_c, ci_l = mpa(d, "crack_initiation_stress_cracks_pa"), mpa(d, "crack_initiation_stress_lateral_pa")
    cd_g, cd_s = mpa(d, "crack_damage_stress_pa"), mpa(d, "crack_damage_stress_specimen_pa")
    peak = mpa(d, "peak_stress_pa")
    # The check: the crack-count sigma_ci (Potyondy and Cundall's) below the whole
    # specimen's volumetric reversal (as a lab's axial and lateral gauges read sigma_cd),
    # below the peak. The lateral-gauge sigma_ci and the middle-half gauge's sigma_cd are
    # reported beside it.
    ok = ci_c is not None and cd_s is not None and ci_c < cd_s < peak
    seeds += 1
    met += ok
    print("| %d | %s | %s | %s | %s | %.1f | %s | %s |" % (seed, cell(ci_c), cell(ci_l), cell(cd_g), cell(cd_s), peak,
                                                       d.get("cracks_at_peak", "-"), "yes" if ok else "no"))
print("\n%d of %d seeds in order." % (met, seeds))
