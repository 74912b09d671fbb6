#!/usr/bin/env bash
# Issue #34's table: walled UCS gauges against the periodic cell, both materials.
# Walled UCS (default loading control) of Table 1 and the calibrated Table-2 material at
# 12x24, 25x50 and 54x108 mm, seeds 1-5; the periodic biaxial at zero confinement (the
# periodic cell's uniaxial test) at 25x50 mm, seeds 1-5; then the report.
#   bash bench/gauge/run_gauge_validation.sh BIN OUT [JOBS] [SIZES] [SEEDS]
# About 12 minutes on 2 cores. More seeds into the same OUT (e.g. SIZES 25x50, SEEDS
# "$(seq 6 20)") sharpen the seed standard deviations; the report reads every run in OUT. The report: /usr/bin/python3 bench/gauge/gauge_report.py OUT
set -uo pipefail
bin=$(realpath "$1") out=$2 jobs=${3:-2} sizes=${4:-"12x24 25x50 54x108"} seeds=${5:-"1 2 3 4 5"}
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
cmds=()
for mat in table1_concrete table2_calibrated; do
  for size in $sizes; do
    w=${size%x*} h=${size#*x}
    for seed in $seeds; do
      cmds+=("$((w * h)) $bin ucs --material $src/specimens/materials/$mat.toml --width $w --height $h --seed $seed --threads 1 --quiet --no-pictures --frames 2 --overwrite --out $out/walled_${mat}_${size}_s$seed")
    done
  done
  # The periodic cells (25x50 only; PERIODIC=0 leaves them out, to re-run walled cases alone).
  case " $sizes " in *" 25x50 "*) periodic_seeds=$seeds ;; *) periodic_seeds="" ;; esac
  [ "${PERIODIC:-1}" = 0 ] && periodic_seeds=""
  for seed in $periodic_seeds; do
    cmds+=("1250 $bin biaxial --periodic --confining-stress 0 --material $src/specimens/materials/$mat.toml --width 25 --height 50 --seed $seed --threads 1 --quiet --no-pictures --frames 2 --overwrite --out $out/periodic_${mat}_25x50_s$seed")
  done
done
# Longest first (the 54 mm cases), so the pool finishes together.
printf '%s\n' "${cmds[@]}" | sort -n -r -k1,1 | cut -d' ' -f2- | xargs -P "$jobs" -I{} bash -c '{} || echo "FAILED: {}"'
/usr/bin/python3 "$src/bench/gauge/gauge_report.py" "$out"
