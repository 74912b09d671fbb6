#!/bin/bash
# Accuracy rows for quasi-static loading control of the Brazilian test (issue #12): discs of
# Table-1 concrete at Rmin 0.27 mm, D 30 and 40 mm at three seeds each and the study's D 54 mm at
# seed 1, each against its own slow reference (factor 0.2, 0.004 m/s). JOBS runs at a
# time, one thread each, longest first. Tabulate with
# /usr/bin/python3 bench/loading_report.py --test brazilian
set -e
bench=${BENCH:-build/bin/bpm2d-bench}
out=${OUT:-bench/results/accuracy_brazilian}
cases=reference,factor_0.8,quasi_static,quasi_static_first_crack
mkdir -p "$out"
printf '%s\n' 54:1 40:1 40:2 40:3 30:1 30:2 30:3 | xargs -P "${JOBS:-2}" -I{} sh -c \
  'd=${1%%:*}; seed=${1##*:}; "$2" --accuracy --accuracy-test brazilian --accuracy-size ${d}x${d} --seed $seed \
     --threads 1 --results "$3" --only "$4" > "$3/log_d${d}_s${seed}.txt" 2>&1' _ {} "$bench" "$out" "$cases"
