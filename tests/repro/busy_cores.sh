#!/usr/bin/env bash
# No wall-clock time in results (docs/physics-notes.md "Reproducibility"): the thread
# governor switches between serial and parallel stepping on measured time, so a run
# beside a busy core steps differently; its results must not. A 12x24 mm UCS on 2
# threads idle, then REPEATS times beside a busy loop pinned to core 0 and beside one
# on every core, each compared bit for bit with the idle run; and once with the
# governor pinned to serial and to parallel stepping.
# Usage: busy_cores.sh BPM2D PYTHON SOURCE_DIR OUT [REPEATS]
set -euo pipefail
bpm2d=$1 py=$2 src=$3 out=$4 repeats=${5:-1}
rm -rf "$out"
mkdir -p "$out"
case_flags=(ucs --width 12 --height 24 --threads 2 --no-pictures --quiet)
"$bpm2d" "${case_flags[@]}" --out "$out/idle" >/dev/null

busy_pids=()
start_busy() {  # CORE...: one busy loop pinned to each
  for core in "$@"; do
    taskset -c "$core" bash -c 'while :; do :; done' &
    busy_pids+=($!)
  done
}
stop_busy() {
  ((${#busy_pids[@]})) && kill "${busy_pids[@]}" 2>/dev/null || true
  wait 2>/dev/null || true
  busy_pids=()
}
trap stop_busy EXIT

cores=$(nproc)
status=0
# The governor's two modes, each pinned for the whole run (BPM2D_THREAD_MODE), give the
# same bits: whichever it picks on a busy machine cannot change the results.
for mode in serial parallel; do
  BPM2D_THREAD_MODE=$mode "$bpm2d" "${case_flags[@]}" --out "$out/mode_$mode" >/dev/null
  "$py" "$src/tools/repro/compare_runs.py" "$out/idle" "$out/mode_$mode" || status=1
done
for ((r = 1; r <= repeats; r++)); do
  start_busy 0
  "$bpm2d" "${case_flags[@]}" --out "$out/busy_one_$r" >/dev/null
  stop_busy
  all=()
  for ((c = 0; c < cores; c++)); do all+=("$c"); done
  start_busy "${all[@]}"
  "$bpm2d" "${case_flags[@]}" --out "$out/busy_all_$r" >/dev/null
  stop_busy
  for name in busy_one_$r busy_all_$r; do
    "$py" "$src/tools/repro/compare_runs.py" "$out/idle" "$out/$name" || status=1
  done
done
((status == 0)) && echo "busy_cores: $repeats x (one busy core, all cores busy) gave the idle run's bits"
exit $status
