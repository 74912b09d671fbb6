#!/bin/bash
# `bpm2d study paper --quick` end to end: every case runs as its own process, the
# report, its tables and figures are written, each of the six claims gets a verdict,
# and a second run skips the finished cases.
set -euo pipefail
bpm2d=$1
python=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bpm2d" study paper --quick --seeds 2 --jobs 2 --out "$out/study" > "$out/log.txt" 2>&1 || { cat "$out/log.txt"; exit 1; }
for f in report.md study.json verdicts.json tables/all_cases.csv tables/ucs_scale.csv tables/ucs_size.csv \
         tables/shear_size.csv tables/brazilian.csv figures/fig8_ucs_vs_scale.png \
         figures/fig9_ucs_vs_particle_size.png figures/fig10_shear_vs_particle_size.png \
         figures/patterns_scale.png figures/patterns_size.png figures/patterns_shear.png \
         figures/cracks_tensile_vs_shear.png figures/claim_a.png figures/claim_e.png figures/claim_f.png \
         split_halves.json; do
  [ -s "$out/study/$f" ] || { echo "missing $f"; exit 1; }
done
"$python" - "$out/study" <<'PY'
import json, sys
d = sys.argv[1]
v = json.load(open(d + "/verdicts.json"))
assert len(v) == 6, v
for x in v:
    assert x["verdict"] in ("confirmed", "refuted", "not resolved"), x
    # Holm's correction can only keep a verdict or undo it.
    assert x["holm"] in (x["verdict"], "not resolved"), x
h = json.load(open(d + "/split_halves.json"))
assert set(h["odd"]) == set("abcef") == set(h["even"]), h
report = open(d + "/report.md").read()
assert "Split halves" in report and "With the small specimens" in report, "report lacks the split halves or the second view"
s = json.load(open(d + "/study.json"))
assert all(c["exit_code"] == 0 for c in s["cases"]), s
assert "Run time" in open(d + "/report.md").read()
PY
# A re-run finds every case finished and only rewrites the report.
"$bpm2d" study paper --quick --seeds 2 --jobs 2 --out "$out/study" > "$out/log2.txt" 2>&1
"$python" -c "import json,sys; s=json.load(open(sys.argv[1])); assert all(c['skipped'] for c in s['cases'])" "$out/study/study.json"
echo "study quick: ok"
