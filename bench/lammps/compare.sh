#!/bin/bash
# bpm2d against LAMMPS (Debian's `lammps`, gran/hooke/history in 2D) on the same work:
# the bench's contacts case, a triangular lattice of 54 x 108 mm at Rmin 0.27 mm
# (14,040 discs, radii 0.5-0.51 of the spacing so each touches its six neighbours,
# ~3 contact pairs per disc), frictional (mu 0.5), between walls, 1 and 2 ranks/threads.
#   bash bench/lammps/compare.sh build/bin/bpm2d-bench [results-dir]
# Needs: apt-get install -y lammps (mpirun comes with it). Writes lammps.md.
set -euo pipefail
bench=$1
results=${2:-bench/results}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$here/make_lattice.py" "$work/lattice.data"
steps=5000
{
  echo "# bpm2d against LAMMPS on the same packing"
  echo
  echo "\`bash bench/lammps/compare.sh build/bin/bpm2d-bench\` at $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $(date -u +%F)."
  echo "LAMMPS $(lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -1), ${steps} timed steps after 1000 warm-up steps."
  echo
  echo "| engine | ranks or threads | discs | M particle-steps/s |"
  echo "|---|---|---|---|"
} > "$work/lammps.md"
for np in 1 2; do
  (cd "$work" && mpirun --allow-run-as-root --oversubscribe -np $np lmp -in "$here/in.granular2d" \
      -var steps $steps -log log.$np -screen none)
  loop=$(grep "^Loop time" "$work/log.$np" | tail -1)
  # "Loop time of T on P procs for N steps with M atoms"
  rate=$(echo "$loop" | awk '{printf "%.2f", $9 * $12 / $4 / 1e6}')
  atoms=$(echo "$loop" | awk '{print $12}')
  echo "| LAMMPS gran/hooke/history | $np | $atoms | $rate |" >> "$work/lammps.md"
done
for t in 1 2; do
  line=$("$bench" --cases contacts --sizes 54x108 --threads $t --steps $steps --repeats 3 --results "$work/bpm" | tail -1)
  rate=$(echo "$line" | sed -n 's/.* \([0-9.]*\) M particle-steps\/s.*/\1/p')
  n=$(echo "$line" | awk '{print $5}')
  echo "| bpm2d (median of 3) | $t | $n | $rate |" >> "$work/lammps.md"
done
mkdir -p "$results"
cp "$work/lammps.md" "$results/lammps.md"
cat "$results/lammps.md"
