#!/usr/bin/env bash
# How far the default build (float force slots) and the reference build (double) part
# along one trajectory (issue #35): both start from the same packing (a 54x108 mm
# genesis, 14,000-odd discs, written once by the default build), bond it and load it as
# a UCS at the paper's constant 0.016 m/s for STEPS steps, a checkpoint every 100 steps;
# bench/trajectory_report.py gives the largest and RMS position difference per 100 steps,
# in units of Rmin.
#   bash bench/trajectory_compare.sh DEFAULT_BPM2D REFERENCE_BPM2D OUTDIR [STEPS]
set -euo pipefail
default=$1 reference=$2 out=$3 steps=${4:-3000}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
mkdir -p "$out"
if [[ ! -f $out/specimen/run.h5 ]]; then
  # The genesis only: a UCS stopped at its first history sample.
  "$default" ucs --width 54 --height 108 --threads 2 --no-pictures --quiet --overwrite --constant-rate \
    --strain-limit 1e-6 --out "$out/specimen" > /dev/null
fi
cat > "$out/trajectory.toml" <<TOML
[specimen]
shape = "file"
packing_file = "$out/specimen/run.h5"
packing_group = "/frames/000000"

[material]
$(sed -n '/^\[material\]/,$p' "$root/specimens/materials/table1_concrete.toml" | tail -n +2)

[bonds]
mode = "all"

[test]
kind = "ucs"
loading = "constant"
max_steps = $steps
history_every = 100

[run]
threads = 2
TOML
for build in default reference; do
  bin=$default
  [[ $build == reference ]] && bin=$reference
  rm -rf "$out/$build"
  mkdir -p "$out/$build"
  "$bin" run "$out/trajectory.toml" --out "$out/$build/run" --no-pictures --quiet \
    --checkpoint "$out/$build/state.h5" --checkpoint-every 100 > "$out/$build/log.txt" 2>&1 || true
done
/usr/bin/python3 "$here/trajectory_report.py" "$out"
