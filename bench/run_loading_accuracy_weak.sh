#!/usr/bin/env bash
# Accuracy rows of the quasi-static loading control on the weak material (issue #34 item
# 5): the calibrated Table-2 material at 25x50 and 54x108 mm, seeds 1 and 2, each
# specimen's default-rate and quasi-static runs against its own slow reference (time-step
# factor 0.2, 0.004 m/s, constant rate); and Table 1 at 25x50 mm, seeds 1 and 2, the rows
# the control's default rests on, re-measured on the same engine. Each specimen is built
# by `bpm2d run` (a scene of the material file, no test, its final state saved) and
# tested by `bpm2d-bench --accuracy --specimen`, one process and one thread a specimen,
# JOBS at a time: about 45 minutes on 2 cores.
#   bash bench/run_loading_accuracy_weak.sh BIN_DIR [OUT] [JOBS]
# writes OUT/<material>/accuracy.jsonl and, by bench/loading_report.py, accuracy_loading.md.
set -uo pipefail
bin=$(realpath "${1:-build/bin}")
src=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${2:-$src/bench/results/accuracy_loading_weak}") jobs=${3:-2}
cases=reference,factor_0.8,quasi_static
source "$src/bench/weak_specimen.sh"
one_specimen() {
  local mat=$1 size=$2 seed=$3 dir=$out/$1/specimen_$2_s$3
  build_weak_specimen "$mat" "$size" "$seed" &&
    "$bin/bpm2d-bench" --accuracy --accuracy-size "$size" --seed "$seed" --threads 1 --results "$dir" \
      --specimen "$dir/specimen.h5" --only "$cases" > "$dir/log.txt" 2>&1 || echo "FAILED: $mat $size seed $seed"
}
export -f one_specimen build_weak_specimen
export bin src out cases
# Longest first, so the pool finishes together; one folder a specimen (no two processes
# append to one file), merged below.
printf '%s\n' "table1_concrete 25x50 1" "table1_concrete 25x50 2" "table2_calibrated 54x108 1" \
  "table2_calibrated 54x108 2" "table2_calibrated 25x50 1" "table2_calibrated 25x50 2" |
  xargs -P "$jobs" -L 1 bash -c 'one_specimen "$@"' _
for mat in table1_concrete table2_calibrated; do
  cat "$out/$mat"/specimen_*/accuracy.jsonl > "$out/$mat/accuracy.jsonl"
  /usr/bin/python3 "$src/bench/loading_report.py" "$out/$mat"
done
