#!/bin/bash
# Every measurement of issue #12 in one go, on a quiet 2-core machine (about 25 min, the
# study excluded; --study adds `bpm2d study paper --seeds 3`, about 15 min more).
# Results: bench/results/issue12/*/latest.md + results.jsonl, memory.md, lammps.md,
# and the 54x108 time-to-solution rows in bench/results/ucs_54x108/accuracy.jsonl.
set -euo pipefail
bench=${BENCH:-build/bin/bpm2d-bench}
out=bench/results/issue12
mkdir -p $out
rm -f $out/profile.txt
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)" | tee $out/load.txt
# Targets 2 and 4: 15,000-disc lattices and the 40-disc specimen, 1 and 2 threads.
$bench --cases contacts,bonded --sizes 3x6,54x108 --threads 1,2 --repeats 5 --results $out/throughput
# Before and after in one invocation, when the issue's baseline build is given (BASE=12a6c62's bpm2d-bench).
if [ -n "${BASE:-}" ]; then
  /usr/bin/python3 bench/ab_compare.py $BASE $bench --label-before 12a6c62 --label-after "$(git rev-parse --short HEAD)" \
    --rounds 3 --out $out/before_after.md -- \
    --cases contacts,bonded --sizes 3x6,54x108 --threads 1,2 --repeats 3
fi
# Target 3: a million discs (432x864 mm), fewer steps (setup is a minute), against 54x108 above.
$bench --cases contacts,bonded --sizes 432x864 --threads 2 --steps 600 --repeats 3 --results $out/million
# Target 5: a busy process on the last core.
$bench --busy-core --cases contacts,bonded --sizes 54x108 --threads 1,2 --repeats 3 --results $out/busy
# Target 3: bytes per disc, lattices and the real Table-1 specimen.
$bench --memory --cases contacts,bonded --sizes 54x108 --specimen bench/results/ucs_54x108/specimen.h5 \
  --results $out/memory
# The profile of the final state: perf (cpu-clock samples; this VM has no hardware
# counters) of the bonded 54x108 case on 1 and 2 threads, beside the engine's phase timers above.
if command -v perf > /dev/null; then
  for t in 1 2; do
    perf record -e cpu-clock -F 2000 -o /tmp/bpm2d-perf.data $bench --cases bonded --sizes 54x108 --threads $t \
      --steps 4000 --repeats 1 --results /tmp/bpm2d-perf > /dev/null 2>&1
    { echo "## bonded-54x108, $t thread(s): perf report --no-children (cpu-clock)"; \
      perf report -i /tmp/bpm2d-perf.data --no-children --percent-limit 1 --stdio 2>/dev/null | grep -E "^ +[0-9]"; } \
      >> $out/profile.txt
  done
fi
# Target 1: LAMMPS on the same packing (apt-get install -y lammps).
if command -v lmp > /dev/null; then bash bench/lammps/compare.sh $bench $out; fi
# Target 6: time to solution, then (--study) the paper study.
bash bench/time_to_solution.sh "$@"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a $out/load.txt
