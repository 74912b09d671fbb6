#!/usr/bin/env bash
# Mixed precision against the reference build (issue #35): the default build stores the
# force slots, net forces, bond strengths and rebuild references in float; the reference
# build (-DBPM_REFERENCE_PRECISION=ON) keeps them in double. SEEDS seeds of the 12x24 mm
# UCS and of the 54 mm Brazilian disc (Table 1, the commands' defaults) with each binary,
# two runs at a time (1 thread each), then bench/precision_report.py tabulates means,
# (over the completed runs; a seed whose genesis fails in either build is left out and named)
# spreads, standard errors and Welch's t for each result.
#   bash bench/precision_compare.sh DEFAULT_BPM2D REFERENCE_BPM2D SEEDS OUTDIR
set -euo pipefail
default=$1 reference=$2 seeds=$3 out=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
jobs=()
for seed in $(seq 1 "$seeds"); do
  for build in default reference; do
    bin=$default
    [[ $build == reference ]] && bin=$reference
    jobs+=("$bin ucs --width 12 --height 24 --seed $seed --threads 1 --no-pictures --quiet --overwrite --out $out/ucs_12x24/$build/seed$seed")
    jobs+=("$bin brazilian --diameter 54 --seed $seed --threads 1 --no-pictures --quiet --overwrite --out $out/brazilian_54/$build/seed$seed")
  done
done
# Finished runs are kept: a re-run does only what is missing.
printf '%s\n' "${jobs[@]}" | while read -r line; do
  dir=${line##*--out }
  [[ -f $dir/summary.json ]] || echo "$line"
done | xargs -P 2 -I{} bash -c '{} > /dev/null' || true  # a seed whose genesis fails is reported, not fatal
/usr/bin/python3 "$here/precision_report.py" "$out"
