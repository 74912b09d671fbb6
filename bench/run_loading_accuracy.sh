#!/bin/bash
# Accuracy rows for the quasi-static loading control (issue #12): three sizes x three
# seeds, each against its own slow reference, plus 25x50 and 54x108 at seed 1. About
# 40 min on one core for the small sizes, about 1.5 h more for the 54x108 reference.
# Tabulate with: /usr/bin/python3 bench/loading_report.py
set -e
bench=${BENCH:-build/bin/bpm2d-bench}
out=bench/results/accuracy_loading
cases=reference,factor_0.8,quasi_static,quasi_static_first_crack,quasi_static_x16
for size in 6x12 12x24 18x36; do
  for seed in 1 2 3; do
    $bench --accuracy --accuracy-size $size --seed $seed --threads 1 --results $out --only $cases
  done
done
$bench --accuracy --accuracy-size 25x50 --seed 1 --threads 1 --results $out --only $cases
# The 54x108 mm Table-1 specimen of the time-to-solution target (seed 1, made by the
# first run that needs it), its reference on one thread.
$bench --accuracy --accuracy-size 54x108 --specimen bench/results/ucs_54x108/specimen.h5 --threads 1 \
  --results bench/results/ucs_54x108 --only $cases
