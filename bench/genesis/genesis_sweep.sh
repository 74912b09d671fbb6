#!/usr/bin/env bash
# Issue #34 item 6: genesis of the study's 54 x 108 mm rectangle at each particle size of
# its size series, seeds 1-20 (a free run of 0 steps after genesis: the specimen only).
#   bash bench/genesis/genesis_sweep.sh BIN OUT [JOBS] [SEEDS] [SIZES]
# Then /usr/bin/python3 bench/genesis/genesis_report.py OUT.
set -uo pipefail
bin=$(realpath "$1") out=$2 jobs=${3:-2} seeds=${4:-20} sizes=${5:-"0.27 0.47 0.67 0.87 1.07 1.87 2.27"}
mkdir -p "$out/scenes"
cmds=()
for size in $sizes; do
  for seed in $(seq 1 "$seeds"); do
    name=g_${size}_s$seed
    cat > "$out/scenes/$name.toml" <<T
[specimen]
shape = "rectangle"
width = "54 mm"
height = "108 mm"
particle_size = "$size mm"
[test]
kind = "none"
[run]
steps = 0
seed = $seed
threads = 1
[output]
frames = 0
pictures = false
T
    cmds+=("$bin run $out/scenes/$name.toml --out $out/$name --overwrite --quiet")
  done
done
printf '%s\n' "${cmds[@]}" | xargs -P "$jobs" -I{} bash -c '{} > /dev/null 2>&1; true'
/usr/bin/python3 "$(dirname "$0")/genesis_report.py" "$out"
