#!/usr/bin/env bash
# `bpm2d calibrate` (issue #15 item 1): targets the engine itself made (Table 1 on an
# 8 x 16 mm UCS and a 12 mm disc, seed 1: E, nu, BTS) are recovered within the
# tolerances from a start 2x off (moduli doubled, bond strengths halved) in at most 6
# iterations; a second call reuses every run; the calibrated material runs as a
# --material file; an unreachable UCS/BTS ratio stops at once with exit 2, naming it.
set -uo pipefail
bin=$(realpath "$1") py=$2 src=$(realpath "$3/..")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
fails=0
size="--width 8 --height 16 --diameter 12 --seeds 1 --jobs 2"
"$bin" ucs --width 8 --height 16 --seed 1 --threads 1 --quiet --no-pictures --out ref_ucs || fails=$((fails + 1))
"$bin" brazilian --diameter 12 --seed 1 --threads 1 --quiet --no-pictures --out ref_bts || fails=$((fails + 1))
read -r e nu bts < <("$py" -c "
import json
u, b = json.load(open('ref_ucs/summary.json')), json.load(open('ref_bts/summary.json'))
print(u['youngs_modulus_pa'] / 1e9, u['poisson_ratio'], b['tensile_strength_pa'] / 1e6)")
sed -e 's/"12 GPa"/"24 GPa"/; s/"1.7 GPa"/"3.4 GPa"/; s/"50 MPa"/"25 MPa"/g; s/"5 MPa"/"2.5 MPa"/g' \
  "$src/specimens/materials/table1_concrete.toml" > off.toml
targets="--target-e $e --target-nu $nu --target-bts $bts"
"$bin" calibrate $targets $size --material off.toml --max-iterations 6 --out cal > cal.log 2>&1 \
  || { echo "FAIL calibrate"; cat cal.log; fails=$((fails + 1)); }
"$py" - "$e" "$nu" "$bts" <<'PY' || { cat cal/calibration.md; fails=$((fails + 1)); }
import json, sys
e, nu, bts = map(float, sys.argv[1:])
c = json.load(open("cal/calibration.json"))
last = c["iterations"][-1]
assert c["outcome"] == "converged", c["outcome"]
assert abs(last["youngs_modulus_gpa"] / e - 1) <= 0.05 and abs(last["poisson_ratio"] - nu) <= 0.02, last
assert abs(last["bts_mpa"] / bts - 1) <= 0.05, last
first = c["iterations"][0]
assert abs(first["bts_mpa"] / bts - 1) > 0.3, first  # the start was well off
print("calibrate: converged in %d iterations, %d runs: E %.3g (target %.3g) GPa, nu %.3g (%.3g), BTS %.3g (%.3g) MPa" %
      (len(c["iterations"]), c["runs_made"], last["youngs_modulus_gpa"], e, last["poisson_ratio"], nu, last["bts_mpa"], bts))
PY
# Run again: every run is found done.
"$bin" calibrate $targets $size --material off.toml --max-iterations 6 --out cal > cal2.log 2>&1 || fails=$((fails + 1))
"$py" -c "import json; c = json.load(open('cal/calibration.json')); assert c['runs_made'] == 0 and c['runs_reused'] > 0, c" \
  || { echo "FAIL runs not reused"; fails=$((fails + 1)); }
"$bin" ucs --width 3 --height 6 --material cal/calibrated_material.toml --quiet --no-pictures --out check \
  || { echo "FAIL calibrated material"; fails=$((fails + 1)); }
[[ -s cal/calibration.png ]] || { echo "FAIL no calibration.png"; fails=$((fails + 1)); }
msg=$("$bin" calibrate --target-ucs 300 --target-bts 3 --width 6 --height 12 --diameter 10 --seeds 1 --out far 2>&1); rc=$?
[[ $rc -eq 2 ]] && grep -q "out of reach" <<<"$msg" && grep -q "UCS/BTS = 100 asked" <<<"$msg" \
  || { echo "FAIL unreachable: $rc $msg"; fails=$((fails + 1)); }
msg=$("$bin" calibrate --out none 2>&1); rc=$?
[[ $rc -ne 0 ]] && grep -q "no target" <<<"$msg" || { echo "FAIL no target: $rc $msg"; fails=$((fails + 1)); }
echo "$fails failed"
[[ $fails -eq 0 ]]
