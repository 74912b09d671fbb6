#!/bin/bash
# Time to solution (issue #12 target 6): the 54x108 mm Table-1 UCS at Rmin 0.27 mm, seed
# 1, from the saved specimen to the post-peak stop, on 2 threads, default (quasi-static)
# loading and the paper's constant rate; rows in bench/results/ucs_54x108/accuracy.jsonl
# beside the reference (bench/run_loading_accuracy.sh). Then the paper study, 3 seeds.
set -e
bench=${BENCH:-build/bin/bpm2d-bench}
cli=${CLI:-build/bin/bpm2d}
out=bench/results/ucs_54x108
$bench --accuracy --accuracy-size 54x108 --specimen $out/specimen.h5 --threads 2 --results $out \
  --only quasi_static,factor_0.8
/usr/bin/python3 bench/loading_report.py
if [ "$1" = "--study" ]; then
  /usr/bin/time -v $cli study paper --seeds 3 --out out/study_paper 2> $out/study_time.txt
  grep -E "Elapsed|Maximum resident" $out/study_time.txt
fi
