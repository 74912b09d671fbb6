#!/usr/bin/env python3
"""Tabulates bench/genesis/genesis_sweep.sh: per particle size, how many seeds built a
specimen, the servo's end stress and the failures' reasons. Writes OUT/genesis_sweep.md."""
import collections
import glob
import json
import os
import sys

out = sys.argv[1]
rows = collections.defaultdict(list)
for d in sorted(glob.glob(os.path.join(out, "g_*_s*"))):
    _, size, seed = os.path.basename(d).split("_")
    try:
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        s = {"status": "no summary", "stop_reason": str(e)}
    rows[float(size)].append((int(seed[1:]), s))
md = ["# Genesis sweep: 54 x 108 mm, seeds x particle sizes", "",
      "| particle size (mm) | seeds | built | servo end stress (MPa), min-max | stress at bonding (MPa), min-max "
      "| bonds broken by the release, max | floaters left, max | discs | failed: seed and reason |",
      "|---|---|---|---|---|---|---|---|---|"]
for size in sorted(rows):
    r = sorted(rows[size])
    ok = [s for _, s in r if s.get("status") == "completed"]
    iso = [s.get("genesis_isotropic_stress_pa", 0) / 1e6 for s in ok]
    n = [s.get("n_particles", 0) for s in ok]
    bonding = [s["genesis_bonding_stress_pa"] / 1e6 for s in ok if "genesis_bonding_stress_pa" in s]
    broken = [s.get("genesis_release_broken_bonds", 0) for s in ok]
    floaters = [s.get("genesis_floaters_left", 0) for s in ok]
    bad = ["seed %d: %s" % (k, (s.get("stop_reason") or s.get("status"))[:160]) for k, s in r
           if s.get("status") != "completed"]
    span = lambda v, f: (f + "-" + f) % (min(v), max(v)) if v else "-"
    md.append("| %g | %d | %d | %s | %s | %s | %s | %s | %s |" % (
        size, len(r), len(ok), span(iso, "%.4f"), span(bonding, "%.4f"), max(broken) if broken else "-",
        max(floaters) if floaters else "-", span(n, "%d"), "; ".join(bad) or "none"))
with open(os.path.join(out, "genesis_sweep.md"), "w") as f:
    f.write("\n".join(md) + "\n")
print("\n".join(md))
