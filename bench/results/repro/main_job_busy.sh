#!/usr/bin/env bash
# The README main job beside busy loops (issue #35 item 2): 3 x one busy core, 3 x both.
set -u
bin=$1 py=/usr/bin/python3 cmp=/work/main/tools/repro/compare_runs.py out=/tmp/mj
rm -rf $out; mkdir -p $out
$bin ucs --out $out/idle --no-pictures --quiet
for r in 1 2 3; do
  for cores in "0" "0 1"; do
    pids=()
    for c in $cores; do taskset -c $c bash -c 'while :; do :; done' & pids+=($!); done
    name=busy_$(echo $cores | tr ' ' '_')_$r
    /usr/bin/time -f "$name %e s" $bin ucs --out $out/$name --no-pictures --quiet
    kill "${pids[@]}"; wait 2>/dev/null
    $py $cmp $out/idle $out/$name
  done
done
