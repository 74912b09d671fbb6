#!/bin/bash
# Before/after on one thread each, measured at the same moment: both binaries run at once,
# one pinned to each core, the cores swapped every round. On a VM whose speed drifts by
# 20-40% between minutes (2026-12-20: AMD EPYC, 2.4-3.0 GHz measured), alternating runs
# (ab_compare.py) cannot settle a 10% change; paired runs see the same machine state.
# Then /usr/bin/python3 bench/pair_report.py OUTDIR tabulates the per-round ratios.
#   bash bench/pair_ab.sh BEFORE_BENCH AFTER_BENCH ROUNDS OUTDIR -- bpm2d-bench args (1 thread)
set -euo pipefail
before=$1 after=$2 rounds=$3 out=$4
shift 4
[[ ${1:-} == -- ]] && shift
mkdir -p "$out"
for r in $(seq 1 "$rounds"); do
  if ((r % 2)); then cb=0 ca=1; else cb=1 ca=0; fi
  taskset -c $cb "$before" "$@" --results "$out/before_$r" > /dev/null &
  taskset -c $ca "$after" "$@" --results "$out/after_$r" > /dev/null &
  wait
done
