#!/usr/bin/env bash
# Issue #36's table: Table 1, the calibrated Table-2 material and concrete_flatjoint side
# by side on the specimens of their calibration, on fresh genesis: a 54 mm Brazilian
# disc (Table 2 with 0.3 of its discs clumps of two, as it was calibrated) and a 54 x
# 108 mm UCS at Rmin 0.27 mm, seeds 6-10 (none of them a packing calibrated on); the
# biaxial envelope (0/2/5/10 MPa) at 25 x 50 mm, seeds 1-3. Then the report.
#   bash bench/flatjoint/side_by_side.sh BIN OUT [JOBS] [SEEDS] [MATERIALS]
# About 25 minutes on 2 cores. The report: /usr/bin/python3 bench/flatjoint/side_by_side.py OUT
set -uo pipefail
bin=$(realpath "$1") out=$2 jobs=${3:-2} seeds=${4:-"6 7 8 9 10"}
materials=${5:-"table1_concrete table2_calibrated concrete_flatjoint"}
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
cmds=()
for mat in $materials; do
  # A name of specimens/materials/, or a path to a material file (labelled by its name).
  file=$src/specimens/materials/$mat.toml
  case $mat in *.toml) file=$(realpath "$mat") mat=$(basename "$mat" .toml) ;; esac
  clumps=""
  [ "$mat" = table2_calibrated ] && clumps="--clump-fraction 0.3"
  for seed in $seeds; do
    cmds+=("9 $bin ucs --material $file --width 54 --height 108 --seed $seed --threads 1 --quiet --no-pictures --frames 2 --overwrite --out $out/${mat}/ucs_s$seed")
    cmds+=("3 $bin brazilian --material $file --diameter 54 $clumps --seed $seed --threads 1 --quiet --no-pictures --frames 2 --overwrite --out $out/${mat}/bts_s$seed")
  done
  for seed in 1 2 3; do
    for s3 in 0 2 5 10; do
      cmds+=("1 $bin biaxial --material $file --width 25 --height 50 --confining-stress $s3 --seed $seed --threads 1 --quiet --no-pictures --frames 2 --overwrite --out $out/${mat}/biaxial/seed_$seed/sigma3_$s3")
    done
  done
done
# Longest first (the 54 x 108 mm UCS), so the pool finishes together; a run whose
# summary says completed is kept (the script resumes an interrupted table).
printf '%s\n' "${cmds[@]}" | sort -n -r -s -k1,1 | cut -d' ' -f2- |
  xargs -P "$jobs" -I{} bash -c 'd=$(sed "s/.*--out //" <<<"{}"); grep -qs "\"status\": \"completed\"" "$d/summary.json" || {} || echo "FAILED: {}"'
labels=()
for mat in $materials; do labels+=("$(basename "$mat" .toml)"); done
/usr/bin/python3 "$src/bench/flatjoint/side_by_side.py" "$out" "${labels[@]}"
