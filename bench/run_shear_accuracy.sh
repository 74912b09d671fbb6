#!/bin/bash
# Accuracy rows for quasi-static loading control of the direct shear test (issue #12):
# the study's notched 75 x 100 mm box under 8 MPa at Rmin 0.57, 0.67 and 0.77 mm, three
# seeds each, plus Rmin 0.47 mm (the study's largest shear model) at seed 1; each
# specimen against its own slow reference (factor 0.2, 0.004 m/s). JOBS runs at a time,
# one thread each, longest first: about 2.5 core-hours. Tabulate with
# /usr/bin/python3 bench/loading_report.py --test shear
set -e
bench=${BENCH:-build/bin/bpm2d-bench}
out=${OUT:-bench/results/accuracy_shear}
cases=reference,factor_0.8,quasi_static,quasi_static_first_crack
mkdir -p "$out"
runs="0.47:1"
for size in 0.57 0.67 0.77; do
  for seed in 1 2 3; do runs="$runs $size:$seed"; done
done
printf '%s\n' $runs | xargs -P "${JOBS:-2}" -I{} sh -c \
  'size=${1%%:*}; seed=${1##*:}; "$2" --accuracy --accuracy-test shear --particle-size $size --seed $seed \
     --threads 1 --results "$3" --only "$4" > "$3/log_p${size}_s${seed}.txt" 2>&1' _ {} "$bench" "$out" "$cases"
