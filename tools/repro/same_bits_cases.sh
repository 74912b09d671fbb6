#!/usr/bin/env bash
# The cases a change that must not move a result is checked on (a refactor, a
# reorganisation): the README main job, a Brazilian, a direct shear, a biaxial, a
# periodic biaxial, a clumped Brazilian and a checkpoint restart, each run by two
# binaries and compared bit for bit (summary.json and run.h5, tools/repro/compare_runs.py).
# Usage: tools/repro/same_bits_cases.sh BPM2D_A BPM2D_B PYTHON SOURCE_DIR OUT [CASE...]
# With A's folder already complete (OUT/a/<case>/summary.json), A is not run again.
set -euo pipefail
a=$1 b=$2 py=$3 src=$4 out=$5
shift 5
all=(ucs brazilian shear biaxial periodic clumped restart)
cases=("$@")
((${#cases[@]})) || cases=("${all[@]}")
common=(--threads 2 --no-pictures --quiet --overwrite)

run_case() {  # BIN SIDE CASE
  local bin=$1 dir=$out/$2/$3
  case $3 in
    ucs) "$bin" ucs "${common[@]}" --out "$dir" ;;
    brazilian) "$bin" brazilian --diameter 12 "${common[@]}" --out "$dir" ;;
    shear) "$bin" shear --width 30 --particle-size 0.6 "${common[@]}" --out "$dir" ;;
    biaxial) "$bin" biaxial --width 8 --height 16 --confining-stress 5 "${common[@]}" --out "$dir" ;;
    periodic) "$bin" biaxial --periodic --width 8 --height 8 --confining-stress 5 "${common[@]}" --out "$dir" ;;
    clumped) "$bin" brazilian --diameter 10 --clump-fraction 0.3 "${common[@]}" --out "$dir" ;;
    restart)
      # A checkpoint mid-test, resumed to the stop: the same bits as the run in one go.
      mkdir -p "$dir"
      "$bin" ucs --width 8 --height 16 "${common[@]}" --out "$dir/part" --checkpoint "$dir/ck.h5" --checkpoint-every 4000
      local first
      first=$(ls "$dir"/ck_step*.h5 | head -n 1)
      "$bin" resume "$first" --threads 2 --no-pictures --quiet --overwrite --out "$dir/resumed" ;;
  esac
}

status=0
for c in "${cases[@]}"; do
  if [[ ! -f $out/a/$c/summary.json && ! -f $out/a/$c/resumed/summary.json ]]; then run_case "$a" a "$c"; fi
  run_case "$b" b "$c"
  if [[ $c == restart ]]; then
    "$py" "$src/tools/repro/compare_runs.py" "$out/a/$c/resumed" "$out/b/$c/resumed" || status=1
    "$py" "$src/tools/repro/compare_runs.py" "$out/a/$c/part" "$out/b/$c/part" || status=1
  else
    "$py" "$src/tools/repro/compare_runs.py" "$out/a/$c" "$out/b/$c" || status=1
  fi
  echo "same_bits_cases: $c done (status $status)"
done
exit $status
