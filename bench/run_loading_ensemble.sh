#!/usr/bin/env bash
# Ensembles of the loading protocols (issue #34 item 5): on the specimens of
# run_loading_accuracy_weak.sh, each protocol again with its platen speed moved by k parts
# in 1e9 (bench/accuracy.cpp "_p<k>" cases), so that a protocol's bias can be told from
# the chaotic scatter of a specimen's peak, and the quasi-static control with its speed
# changes in steps and no closure cap (quasi_static_steps, the control before) beside
# today's (quasi_static). One job per (specimen, cases), JOBS at a time, one thread each;
# about 25 minutes on 2 cores.
#   bash bench/run_loading_ensemble.sh BIN_DIR [OUT] [JOBS]
# writes OUT/<material>/<specimen>/<job>/accuracy.jsonl and, by bench/loading_ensemble.py,
# OUT/loading_ensemble.md.
set -uo pipefail
bin=$(realpath "${1:-build/bin}")
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${2:-$src/bench/results/accuracy_loading_weak/ensemble}") jobs=${3:-2}
seq_cases() {  # seq_cases NAME FROM TO: NAME_pFROM,...,NAME_pTO
  local k list=""
  for ((k = $2; k <= $3; k++)); do list+="${list:+,}$1_p$k"; done
  echo "$list"
}
source "$src/bench/weak_specimen.sh"
build_specimen() {
  build_weak_specimen "$@" || echo "FAILED genesis: $*"
}
run_cases() {
  local mat=$1 size=$2 seed=$3 job=$4 cases=$5 dir=$out/$1/specimen_$2_s$3
  mkdir -p "$dir/$job"
  "$bin/bpm2d-bench" --accuracy --accuracy-size "$size" --seed "$seed" --threads 1 --results "$dir/$job" \
    --specimen "$dir/specimen.h5" --only "$cases" > "$dir/$job/log.txt" 2>&1 || echo "FAILED: $mat $size $seed $job"
}
export -f build_specimen build_weak_specimen run_cases
export bin src out
specimens=("table2_calibrated 54x108 1" "table2_calibrated 54x108 2" "table2_calibrated 25x50 1"
  "table2_calibrated 25x50 2" "table1_concrete 25x50 1" "table1_concrete 25x50 2")
printf '%s\n' "${specimens[@]}" | xargs -P "$jobs" -L 1 bash -c 'build_specimen "$@"' _
{
  # Longest first, so the pool finishes together. The 54x108 references (35 min each on
  # one core) are not re-run: loading_ensemble.py takes them from the accuracy rows.
  for s in 1 2; do
    echo "table2_calibrated 54x108 $s constant factor_0.8,$(seq_cases factor_0.8 1 4)"
    echo "table2_calibrated 54x108 $s quasi_static quasi_static,quasi_static_steps,$(seq_cases quasi_static 1 4)"
  done
  for s in 1 2; do
    for k in 0 1 2; do
      case=reference_p$k && [ $k = 0 ] && case=reference
      echo "table2_calibrated 25x50 $s $case $case"
    done
  done
  for s in 1 2; do
    echo "table1_concrete 25x50 $s constant factor_0.8,$(seq_cases factor_0.8 1 4)"
    echo "table1_concrete 25x50 $s quasi_static quasi_static,quasi_static_steps,$(seq_cases quasi_static 1 4)"
    echo "table2_calibrated 25x50 $s protocols factor_0.8,$(seq_cases factor_0.8 1 8),quasi_static,quasi_static_steps,$(seq_cases quasi_static 1 8)"
  done
} | xargs -P "$jobs" -L 1 bash -c 'run_cases "$@"' _
/usr/bin/python3 "$src/bench/loading_ensemble.py" "$out" "$src/bench/results/accuracy_loading_weak"
